# `import smoothrt` (pybind11, Debian pybind11-dev): the module links
# libsmoothrt.so and is installed where Debian's python3 looks
# (lib/python3/dist-packages under the prefix).
find_package(Python3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.10 REQUIRED CONFIG)
# NO_EXTRAS: no link-time optimisation of a module that is one file of glue
# (it would only slow the build); visibility is hidden project-wide anyway.
pybind11_add_module(smoothrt_python NO_EXTRAS smoothrt_module.cpp)
set_target_properties(smoothrt_python PROPERTIES OUTPUT_NAME smoothrt
  LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_compile_options(smoothrt_python PRIVATE ${SMOOTHRT_WARNINGS})
target_link_libraries(smoothrt_python PRIVATE smoothrt_shared)

set(SMOOTHRT_PYTHON_DIR lib/python3/dist-packages)
# Finds libsmoothrt from wherever the tree is installed.
file(RELATIVE_PATH SMOOTHRT_PYTHON_TO_LIB /p/${SMOOTHRT_PYTHON_DIR} /p/${CMAKE_INSTALL_LIBDIR})
set_target_properties(smoothrt_python PROPERTIES INSTALL_RPATH "$ORIGIN/${SMOOTHRT_PYTHON_TO_LIB}")
install(TARGETS smoothrt_python LIBRARY DESTINATION ${SMOOTHRT_PYTHON_DIR} COMPONENT python)
