# libsmoothrt, shared (versioned SONAME) and static, made of the internal
# object libraries behind the public API; installed with its headers, a CMake
# package (find_package(smoothrt 0.2) -> smoothrt::smoothrt, and
# smoothrt::smoothrt_static) and a pkg-config file. Included from the top
# CMakeLists.txt once every object library exists.

set(SMOOTHRT_LIBRARY_OBJECTS smoothrt_api smoothrt_core smoothrt_thirdparty)
if(SMOOTHRT_VULKAN)
  list(APPEND SMOOTHRT_LIBRARY_OBJECTS smoothrt_vulkan smoothrt_volk)
endif()
# What the objects need at link time; the static library passes them on to
# its users (the CMake package finds them again, smoothrtConfig.cmake.in).
set(SMOOTHRT_LIBRARY_DEPENDENCIES tinyobjloader::tinyobjloader assimp::assimp OpenEXR::OpenEXR
    Threads::Threads ${CMAKE_DL_LIBS})
# (A developer's SMOOTHRT_EMBREE build puts bench's Embree comparison in the
# library; its CMake package then looks for embree too.)
if(SMOOTHRT_EMBREE)
  list(APPEND SMOOTHRT_LIBRARY_DEPENDENCIES embree)
endif()

# The shared library links the objects.
add_library(smoothrt_shared SHARED)
foreach(objects ${SMOOTHRT_LIBRARY_OBJECTS})
  # $<BUILD_INTERFACE:>: the objects are linked in, and the export names no
  # internal target.
  target_link_libraries(smoothrt_shared PRIVATE $<BUILD_INTERFACE:${objects}>)
endforeach()

# The archive holds one relocatable object: the objects joined by `ld -r`,
# with the C symbols of the code compiled in (volk's vk* pointers and volk*
# functions, stb's stbi*) made local. In a plain archive they would stay
# global, hidden visibility or not, and clash with a program's own libvulkan
# or stb. (Not --localize-hidden: inline and template instances are hidden
# too, and a local symbol in a COMDAT group the final link discards breaks
# the references to it.)
set(SMOOTHRT_PRELINKED ${CMAKE_CURRENT_BINARY_DIR}/smoothrt_prelinked.o)
# Each pattern also for the indicator AddressSanitizer defines beside every
# global (__odr_asan.NAME) in the sanitizer build.
set(SMOOTHRT_LOCALIZE)
foreach(pattern vk* volk* stbi* _Z*stbi_*)
  list(APPEND SMOOTHRT_LOCALIZE --localize-symbol=${pattern} --localize-symbol=__odr_asan.${pattern})
endforeach()
set(SMOOTHRT_OBJECT_FILES)
foreach(objects ${SMOOTHRT_LIBRARY_OBJECTS})
  list(APPEND SMOOTHRT_OBJECT_FILES $<TARGET_OBJECTS:${objects}>)
endforeach()
add_custom_command(OUTPUT ${SMOOTHRT_PRELINKED}
  COMMAND ${CMAKE_LINKER} -r -o ${SMOOTHRT_PRELINKED} ${SMOOTHRT_OBJECT_FILES}
  COMMAND ${CMAKE_OBJCOPY} --wildcard ${SMOOTHRT_LOCALIZE} ${SMOOTHRT_PRELINKED}
  DEPENDS ${SMOOTHRT_OBJECT_FILES} ${SMOOTHRT_LIBRARY_OBJECTS}
  COMMAND_EXPAND_LISTS VERBATIM
  COMMENT "Joining libsmoothrt.a's objects, volk and stb made local")
add_library(smoothrt_static STATIC ${SMOOTHRT_PRELINKED})
set_target_properties(smoothrt_static PROPERTIES LINKER_LANGUAGE CXX)

foreach(target smoothrt_shared smoothrt_static)
  target_link_libraries(${target} PRIVATE ${SMOOTHRT_LIBRARY_DEPENDENCIES})
  target_include_directories(${target} PUBLIC
    $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
    $<BUILD_INTERFACE:${CMAKE_CURRENT_BINARY_DIR}/generated/include>
    $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_compile_features(${target} PUBLIC cxx_std_20)
  set_target_properties(${target} PROPERTIES OUTPUT_NAME smoothrt)
endforeach()
# Hidden visibility keeps the internals out; the version script keeps out the
# template instances of libstdc++ and assimp that have default visibility.
target_link_options(smoothrt_shared PRIVATE
  -Wl,--version-script=${CMAKE_CURRENT_SOURCE_DIR}/cmake/libsmoothrt.map)
set_target_properties(smoothrt_shared PROPERTIES LINK_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cmake/libsmoothrt.map)
set_target_properties(smoothrt_shared PROPERTIES EXPORT_NAME smoothrt
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}.${PROJECT_VERSION_MINOR})
set_target_properties(smoothrt_static PROPERTIES EXPORT_NAME smoothrt_static)
add_library(smoothrt::smoothrt ALIAS smoothrt_shared)
add_library(smoothrt::smoothrt_static ALIAS smoothrt_static)

install(TARGETS smoothrt_shared smoothrt_static EXPORT smoothrtTargets
  LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT runtime NAMELINK_COMPONENT dev
  ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR} COMPONENT dev)
install(DIRECTORY include/smoothrt DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} COMPONENT dev
  FILES_MATCHING PATTERN "*.h")
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/generated/include/smoothrt/version.h
  DESTINATION ${CMAKE_INSTALL_INCLUDEDIR}/smoothrt COMPONENT dev)

include(CMakePackageConfigHelpers)
set(SMOOTHRT_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/smoothrt)
install(EXPORT smoothrtTargets NAMESPACE smoothrt:: DESTINATION ${SMOOTHRT_CMAKE_DIR}
  COMPONENT dev)
configure_package_config_file(cmake/smoothrtConfig.cmake.in
  ${CMAKE_CURRENT_BINARY_DIR}/smoothrtConfig.cmake INSTALL_DESTINATION ${SMOOTHRT_CMAKE_DIR})
# 0.x: a minor version may change the API, so only the same 0.MINOR matches.
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/smoothrtConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/smoothrtConfig.cmake
  ${CMAKE_CURRENT_BINARY_DIR}/smoothrtConfigVersion.cmake
  DESTINATION ${SMOOTHRT_CMAKE_DIR} COMPONENT dev)

# pkg-config: `pkg-config --cflags --libs smoothrt`, the shared library
# (-lsmoothrt picks the .so even with --static: the archive is for CMake's
# smoothrt::smoothrt_static, which carries its dependencies).
# The prefix is found from the file's own place, so the tree can be installed
# with any --prefix (or unpacked anywhere) after configuring.
file(RELATIVE_PATH SMOOTHRT_PC_TO_PREFIX /p/${CMAKE_INSTALL_LIBDIR}/pkgconfig /p)
configure_file(cmake/smoothrt.pc.in ${CMAKE_CURRENT_BINARY_DIR}/smoothrt.pc @ONLY)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/smoothrt.pc
  DESTINATION ${CMAKE_INSTALL_LIBDIR}/pkgconfig COMPONENT dev)
