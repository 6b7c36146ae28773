# What `cmake --install` and `cpack -G DEB` ship besides the library
# (library.cmake): the program, its man page and bash completion, and the
# Debian package itself. Included from the top CMakeLists.txt.

install(TARGETS smoothrt RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR} COMPONENT runtime)

# The man page (help2man, from --help and every subcommand's --help) and the
# bash completion (from the same help), both made from the built program.
find_package(Python3 REQUIRED COMPONENTS Interpreter)
math(EXPR SMOOTHRT_NEXT_PYTHON_MINOR "${Python3_VERSION_MINOR} + 1")
find_program(HELP2MAN help2man)
set(SMOOTHRT_PACKAGING ${CMAKE_CURRENT_SOURCE_DIR}/scripts/packaging)
set(SMOOTHRT_COMPLETION ${CMAKE_CURRENT_BINARY_DIR}/share/smoothrt.bash)
file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/share)
add_custom_command(OUTPUT ${SMOOTHRT_COMPLETION}
  COMMAND ${Python3_EXECUTABLE} ${SMOOTHRT_PACKAGING}/make_completion.py $<TARGET_FILE:smoothrt>
          ${SMOOTHRT_COMPLETION}
  DEPENDS smoothrt ${SMOOTHRT_PACKAGING}/make_completion.py
  COMMENT "Writing the bash completion from smoothrt --help")
set(SMOOTHRT_DOC_OUTPUTS ${SMOOTHRT_COMPLETION})
if(HELP2MAN)
  set(SMOOTHRT_MAN ${CMAKE_CURRENT_BINARY_DIR}/share/smoothrt.1.gz)
  add_custom_command(OUTPUT ${SMOOTHRT_MAN}
    COMMAND ${Python3_EXECUTABLE} ${SMOOTHRT_PACKAGING}/make_man_commands.py
            $<TARGET_FILE:smoothrt> ${CMAKE_CURRENT_BINARY_DIR}/share/commands.h2m
    COMMAND ${HELP2MAN} --no-info --no-discard-stderr --section 1
            --name "smooth coarse quad and triangle meshes and ray trace them"
            --include ${CMAKE_CURRENT_BINARY_DIR}/share/commands.h2m
            --output ${CMAKE_CURRENT_BINARY_DIR}/share/smoothrt.1 $<TARGET_FILE:smoothrt>
    COMMAND gzip -9nf ${CMAKE_CURRENT_BINARY_DIR}/share/smoothrt.1
    DEPENDS smoothrt ${SMOOTHRT_PACKAGING}/make_man_commands.py
            ${SMOOTHRT_PACKAGING}/make_completion.py
    COMMENT "Writing the man page with help2man")
  list(APPEND SMOOTHRT_DOC_OUTPUTS ${SMOOTHRT_MAN})
  install(FILES ${SMOOTHRT_MAN} DESTINATION ${CMAKE_INSTALL_MANDIR}/man1 COMPONENT runtime)
else()
  message(WARNING "help2man not found: no man page (Debian: apt-get install help2man)")
endif()
add_custom_target(smoothrt_docs ALL DEPENDS ${SMOOTHRT_DOC_OUTPUTS})
install(FILES ${SMOOTHRT_COMPLETION} DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions
  RENAME smoothrt COMPONENT runtime)

install(FILES cmake/debian/copyright DESTINATION ${CMAKE_INSTALL_DOCDIR} COMPONENT runtime)

# --- the Debian package: cpack -G DEB (in the build folder) -------------------
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGE_NAME smoothrt)
set(CPACK_PACKAGE_VERSION ${PROJECT_VERSION})
set(CPACK_PACKAGE_VENDOR "smoothrt developers")
set(CPACK_PACKAGE_CONTACT "smoothrt developers <smoothrt-dev@example.org>")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY
  "smooth coarse quad and triangle meshes and ray trace them on Vulkan or the CPU")
set(CPACK_PACKAGE_DESCRIPTION
  "smoothrt turns coarse quad, triangle and mixed meshes into bicubic Bezier\n and Curved PN patches and ray traces them with a Vulkan compute shader or\n a CPU reference that gives the same image. The package holds the smoothrt\n program, libsmoothrt with its C++ headers, CMake package and pkg-config\n file, and the Python module.")
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION graphics)
set(CPACK_DEBIAN_PACKAGE_HOMEPAGE "https://example.invalid/smoothrt")
# The shared libraries' own packages (dpkg-shlibdeps), then what is loaded at
# run time rather than linked: the Vulkan loader and a driver (lavapipe
# stands in where there is no GPU), and numpy for the Python module.
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
# The module is built for one CPython ABI (Debian 12's 3.11).
set(CPACK_DEBIAN_PACKAGE_DEPENDS
  "libvulkan1, python3 (>= ${Python3_VERSION_MAJOR}.${Python3_VERSION_MINOR}), python3 (<< ${Python3_VERSION_MAJOR}.${SMOOTHRT_NEXT_PYTHON_MINOR}), python3-numpy")
set(CPACK_DEBIAN_PACKAGE_RECOMMENDS "mesa-vulkan-drivers")
set(CPACK_DEBIAN_PACKAGE_SUGGESTS "libassimp-dev, libopenexr-dev, libtinyobjloader-dev")
set(CPACK_STRIP_FILES ON)
# The shlibs file other packages' dpkg-shlibdeps read, and ldconfig run
# through dpkg's trigger, as lintian asks (CPack's postinst runs it as well,
# which lintian only warns about).
set(CPACK_DEBIAN_PACKAGE_GENERATE_SHLIBS ON)
set(CPACK_DEBIAN_PACKAGE_CONTROL_EXTRA ${CMAKE_CURRENT_SOURCE_DIR}/cmake/debian/triggers)
include(CPack)
