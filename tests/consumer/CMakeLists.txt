# A project outside smoothrt that uses an installed smoothrt as any user
# would: find_package, then link smoothrt::smoothrt (the shared library) or,
# with -DCONSUMER_STATIC=ON, smoothrt::smoothrt_static. Built and run by
# tests/install/consumer_test.sh against a `cmake --install` tree.
cmake_minimum_required(VERSION 3.25)
project(smoothrt_consumer LANGUAGES CXX)
option(CONSUMER_STATIC "link libsmoothrt.a instead of libsmoothrt.so" OFF)
set(CMAKE_CXX_STANDARD 20)
find_package(smoothrt 0.2 REQUIRED)
set(library smoothrt::smoothrt)
if(CONSUMER_STATIC)
  set(library smoothrt::smoothrt_static)
endif()
add_executable(consumer_check consumer_check.cpp)
target_link_libraries(consumer_check PRIVATE ${library})
add_executable(smooth_cube ${SMOOTHRT_EXAMPLES}/smooth_cube.cpp)
target_link_libraries(smooth_cube PRIVATE ${library})
