cmake_minimum_required(VERSION 3.25)
project(smoothrt VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE Release)
endif()

# Every object goes into libsmoothrt.so as well as the programs: position
# independent (Debian's GCC makes PIE executables anyway), and with hidden
# visibility, so that the shared library exports the public API
# (include/smoothrt/, SMOOTHRT_API) and nothing of the internals.
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_CXX_VISIBILITY_PRESET hidden)
set(CMAKE_VISIBILITY_INLINES_HIDDEN ON)
include(GNUInstallDirs)
# Debian's python3 (whose numpy the Python tests use and whose dist-packages
# the module installs into) over any other python3 earlier on PATH (pyenv,
# conda); -DPython3_EXECUTABLE=... picks another.
if(EXISTS /usr/bin/python3 AND NOT DEFINED Python3_EXECUTABLE)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "python3 for the module and its tests")
endif()

option(SMOOTHRT_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(SMOOTHRT_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(SMOOTHRT_VULKAN "Build the Vulkan compute backend" ON)
option(SMOOTHRT_PYTHON "Build the Python module (pybind11); off by itself under the sanitizers" ON)
# Each target's sources compiled eight to a translation unit (CMake's unity
# build): the headers' templates (CLI11, GoogleTest, nlohmann-json, GLM) are
# instantiated once a batch instead of once a file, which halves both of CI's
# builds. -DSMOOTHRT_UNITY_BUILD=OFF builds file by file, as an editor's
# incremental rebuild wants; file-local names must stay unique either way.
option(SMOOTHRT_UNITY_BUILD "Compile sources in batches of eight (CMake unity build)" ON)
if(SMOOTHRT_UNITY_BUILD)
  set(CMAKE_UNITY_BUILD ON)
  set(CMAKE_UNITY_BUILD_BATCH_SIZE 8)
endif()
option(SMOOTHRT_FUZZ "Build only the libFuzzer targets of tests/fuzz (clang; ASan + UBSan)" OFF)

find_package(glm REQUIRED)
find_package(tinyobjloader REQUIRED)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3 REQUIRED)
find_package(Threads REQUIRED)
find_package(GTest REQUIRED)
find_path(STB_INCLUDE_DIR stb/stb_image_write.h REQUIRED)
# Mesh formats other than OBJ (Debian libassimp-dev 5.2) and .exr output
# (Debian libopenexr-dev 3.1), both through their CMake configs.
find_package(assimp 5 REQUIRED CONFIG)
find_package(OpenEXR 3 REQUIRED CONFIG)

# The same arithmetic on every backend: never fuse a*b+c, never fast-math.
# The kernel needs it; the host gets it too so tessellation does not depend
# on the compiler's mood either.
add_compile_options(-ffp-contract=off -fno-fast-math)
if(SMOOTHRT_SANITIZE)
  # -O1 -g1: the usual sanitizer trade, and it keeps CI's compile time down.
  # -Wmaybe-uninitialized is off here: the sanitizers' instrumentation makes
  # GCC 12 report false positives inside libstdc++ (std::regex's std::function).
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                      -fno-sanitize-recover=all -O1 -g1 -Wno-maybe-uninitialized)
  add_link_options(-fsanitize=address,undefined)
endif()
if(SMOOTHRT_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "SMOOTHRT_FUZZ needs clang (libFuzzer): CXX=clang++-14 cmake ...")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer -O1 -g)
  add_link_options(-fsanitize=address,undefined)
endif()
# -Wrestrict is off: GCC 12 reports false positives inside std::string's
# operator+ at -O2 and above (GCC bug 105329).
set(SMOOTHRT_WARNINGS -Wall -Wextra -Werror -Wdouble-promotion)
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  list(APPEND SMOOTHRT_WARNINGS -Wno-restrict)
endif()

# --- core library: everything before "trace", plus the CPU reference -------
file(GLOB SMOOTHRT_CORE_SOURCES CONFIGURE_DEPENDS
  host/mesh/*.cpp host/smooth/*.cpp host/tessellate/*.cpp host/bvh/*.cpp host/patch/*.cpp
  host/scene/*.cpp host/image/*.cpp host/render/*.cpp host/util/*.cpp cpu_ref/*.cpp)
# host/util's helpers keep an object each in a unity build: the CLI may use
# them as well as the public API, and tests/install/check_cli_public_api.py
# tells them from the internals by the objects that define them.
file(GLOB SMOOTHRT_UTIL_SOURCES CONFIGURE_DEPENDS host/util/*.cpp)
set_source_files_properties(${SMOOTHRT_UTIL_SOURCES} PROPERTIES SKIP_UNITY_BUILD_INCLUSION ON)
# The demo scene's mesh is compiled into the program (`smoothrt render` with
# no input needs no files).
file(READ scenes/meshes/catmark_pawn_creased.obj SMOOTHRT_DEMO_MESH_OBJ)
configure_file(host/scene/demo_mesh.h.in ${CMAKE_CURRENT_BINARY_DIR}/generated/scene/demo_mesh.h @ONLY)
configure_file(include/smoothrt/version.h.in
  ${CMAKE_CURRENT_BINARY_DIR}/generated/include/smoothrt/version.h @ONLY)
# The internals are object libraries: the programs and tests link their
# objects directly, and libsmoothrt (.so and .a, below) is made of the same
# objects behind the public API.
add_library(smoothrt_core OBJECT ${SMOOTHRT_CORE_SOURCES})
target_include_directories(smoothrt_core PUBLIC host ${CMAKE_CURRENT_SOURCE_DIR}
  ${CMAKE_CURRENT_BINARY_DIR}/generated ${CMAKE_CURRENT_SOURCE_DIR}/include
  ${CMAKE_CURRENT_BINARY_DIR}/generated/include)
target_include_directories(smoothrt_core SYSTEM PUBLIC ${STB_INCLUDE_DIR})
target_compile_options(smoothrt_core PRIVATE ${SMOOTHRT_WARNINGS})
target_compile_definitions(smoothrt_core PUBLIC SMOOTHRT_VERSION="${PROJECT_VERSION}"
  GLM_FORCE_XYZW_ONLY)
target_link_libraries(smoothrt_core PUBLIC glm::glm tinyobjloader::tinyobjloader
  nlohmann_json::nlohmann_json Threads::Threads assimp::assimp OpenEXR::OpenEXR)

# Third-party single-header implementations live in their own target so our
# warning flags do not apply to them.
add_library(smoothrt_thirdparty OBJECT host/thirdparty/stb_impl.cc)
target_include_directories(smoothrt_thirdparty SYSTEM PUBLIC ${STB_INCLUDE_DIR})
target_link_libraries(smoothrt_core PUBLIC smoothrt_thirdparty)

# Links every internal object library this build has into `target`: objects
# come only from object libraries a target links directly.
function(smoothrt_link_internals target)
  target_link_libraries(${target} PRIVATE smoothrt_core smoothrt_thirdparty)
  foreach(lib smoothrt_api smoothrt_vulkan smoothrt_volk)
    if(TARGET ${lib})
      target_link_libraries(${target} PRIVATE ${lib})
    endif()
  endforeach()
endfunction()

# A fuzzing build is the core library and the fuzzers, nothing else.
if(SMOOTHRT_FUZZ)
  add_subdirectory(tests/fuzz)
  return()
endif()

# --- Vulkan backend ---------------------------------------------------------
if(SMOOTHRT_VULKAN)
  # Headers only: libvulkan.so.1 is opened at run time through volk, so the
  # program starts (and falls back to the CPU) on a machine without it.
  find_package(Vulkan REQUIRED)
  find_path(VOLK_INCLUDE_DIR volk.h REQUIRED)  # Debian: libvulkan-volk-dev
  find_program(GLSLANG_VALIDATOR glslangValidator REQUIRED)
  file(GLOB SMOOTHRT_KERNEL_SOURCES CONFIGURE_DEPENDS shaders/kernel/*.glsl)
  set(SPIRV_HEADER ${CMAKE_CURRENT_BINARY_DIR}/generated/trace_spv.h)
  add_custom_command(
    OUTPUT ${SPIRV_HEADER}
    COMMAND ${CMAKE_COMMAND} -E make_directory ${CMAKE_CURRENT_BINARY_DIR}/generated
    COMMAND ${GLSLANG_VALIDATOR} -V --target-env vulkan1.2 -I${CMAKE_CURRENT_SOURCE_DIR}/shaders
            -I${CMAKE_CURRENT_SOURCE_DIR}/host --vn kTraceSpirv
            -o ${SPIRV_HEADER} ${CMAKE_CURRENT_SOURCE_DIR}/shaders/trace.comp
    DEPENDS shaders/trace.comp shaders/trace_pixel_words.glsl ${SMOOTHRT_KERNEL_SOURCES}
            host/gpu_layout/gpu_layout.h
            host/vulkan/trace_bindings.h
    COMMENT "Compiling trace.comp to SPIR-V")
  add_custom_target(smoothrt_shaders DEPENDS ${SPIRV_HEADER})
  add_library(smoothrt_volk OBJECT host/vulkan/volk_impl.cc)
  target_include_directories(smoothrt_volk SYSTEM PUBLIC ${VOLK_INCLUDE_DIR})
  target_compile_definitions(smoothrt_volk PUBLIC VK_NO_PROTOTYPES)
  target_link_libraries(smoothrt_volk PUBLIC Vulkan::Headers ${CMAKE_DL_LIBS})
  file(GLOB SMOOTHRT_VULKAN_SOURCES CONFIGURE_DEPENDS host/vulkan/*.cpp)
  add_library(smoothrt_vulkan OBJECT ${SMOOTHRT_VULKAN_SOURCES})
  add_dependencies(smoothrt_vulkan smoothrt_shaders)
  # Vulkan create-info structs are written with designated initialisers that
  # leave the other members zero on purpose.
  target_compile_options(smoothrt_vulkan PRIVATE ${SMOOTHRT_WARNINGS}
    -Wno-missing-field-initializers)
  target_link_libraries(smoothrt_vulkan PUBLIC smoothrt_core smoothrt_volk)
  target_compile_definitions(smoothrt_vulkan PUBLIC SMOOTHRT_HAVE_VULKAN=1)
endif()

# --- the library: public API (include/smoothrt/) over the internals ----------
# host/bench is `smoothrt bench`'s work (smoothrt::bench).
file(GLOB SMOOTHRT_API_SOURCES CONFIGURE_DEPENDS host/api/*.cpp host/bench/*.cpp)
list(REMOVE_ITEM SMOOTHRT_API_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/host/bench/embree_compare.cpp
  ${CMAKE_CURRENT_SOURCE_DIR}/host/bench/embree_builder.cpp)
add_library(smoothrt_api OBJECT ${SMOOTHRT_API_SOURCES})
target_compile_options(smoothrt_api PRIVATE ${SMOOTHRT_WARNINGS})
target_link_libraries(smoothrt_api PUBLIC smoothrt_core)
if(SMOOTHRT_VULKAN)
  target_link_libraries(smoothrt_api PUBLIC smoothrt_vulkan)
endif()
# `smoothrt bench` against Embree on the same triangles and rays (Debian's
# libembree-dev 3.13.5); off by default, never needed to build or test.
option(SMOOTHRT_EMBREE "Compare with Embree in smoothrt bench" OFF)
if(SMOOTHRT_EMBREE)
  find_package(embree 3 REQUIRED)
  target_sources(smoothrt_api PRIVATE host/bench/embree_compare.cpp host/bench/embree_builder.cpp)
  target_link_libraries(smoothrt_api PUBLIC embree)
  target_compile_definitions(smoothrt_api PRIVATE SMOOTHRT_HAVE_EMBREE=1)
endif()
include(cmake/library.cmake)

# --- command-line program ---------------------------------------------------
# The program is a user of the library: it links libsmoothrt.a, the archive
# that is installed, and its sources include only the public headers, their
# own (host/cli) and the generic helpers of host/util (install.cli_public_api
# holds them to that). Static, so that the program needs no library path and
# the one registry of files being written (util/atomic_file.h) is the
# library's own.
file(GLOB SMOOTHRT_CLI_SOURCES CONFIGURE_DEPENDS host/cli/*.cpp)
add_executable(smoothrt ${SMOOTHRT_CLI_SOURCES})
target_include_directories(smoothrt PRIVATE host)
target_compile_options(smoothrt PRIVATE ${SMOOTHRT_WARNINGS})
target_link_libraries(smoothrt PRIVATE smoothrt_static CLI11::CLI11 nlohmann_json::nlohmann_json)
# CLI11 (header-only in Debian) and json take four seconds to parse in each
# of the program's files: parsed once.
target_precompile_headers(smoothrt PRIVATE <CLI/CLI.hpp> <nlohmann/json.hpp> <string> <vector>)

include(cmake/package.cmake)

# The Python module: not in the sanitizer build, whose instrumented
# libsmoothrt.so python3 could only load with the sanitizer runtime preloaded.
if(SMOOTHRT_PYTHON AND NOT SMOOTHRT_SANITIZE)
  add_subdirectory(python)
endif()

# --- tests ------------------------------------------------------------------
enable_testing()
file(GLOB SMOOTHRT_TEST_SOURCES CONFIGURE_DEPENDS tests/*.cpp)
if(NOT SMOOTHRT_VULKAN)
  list(FILTER SMOOTHRT_TEST_SOURCES EXCLUDE REGEX "/tests/vulkan_[^/]*\\.cpp$")
endif()
add_executable(smoothrt_tests ${SMOOTHRT_TEST_SOURCES})
target_compile_options(smoothrt_tests PRIVATE ${SMOOTHRT_WARNINGS})
# GoogleTest's and nlohmann-json's headers, parsed once instead of in each
# test file: half a minute off each of CI's two builds (3m12 -> 2m43).
target_precompile_headers(smoothrt_tests PRIVATE <gtest/gtest.h> <nlohmann/json.hpp>
  <glm/glm.hpp> <filesystem> <string> <vector> <cmath>)
# With the header precompiled, GCC (12 here) reports false -Wstringop-overflow
# and -Warray-bounds inside libstdc++'s std::string (`"x" + std::string`,
# memcpy of a length it cannot bound) in a dozen test files; GCC's middle-end
# warnings are known for such false positives, so the tests go without them.
if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
  target_compile_options(smoothrt_tests PRIVATE -Wno-stringop-overflow -Wno-array-bounds)
endif()
# OpenEXR: the tests read the .exr files back with the library itself.
target_link_libraries(smoothrt_tests PRIVATE GTest::gtest GTest::gtest_main OpenEXR::OpenEXR)
smoothrt_link_internals(smoothrt_tests)
target_compile_definitions(smoothrt_tests PRIVATE
  SMOOTHRT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
  SMOOTHRT_BINARY="$<TARGET_FILE:smoothrt>")
add_dependencies(smoothrt_tests smoothrt)
if(SMOOTHRT_SANITIZE)
  # Keeps lavapipe loaded so LeakSanitizer does not take its start-up
  # allocation for a leak once the loader unmaps it (see the file).
  target_sources(smoothrt PRIVATE host/sanitizer/resident_icd.cpp)
  target_sources(smoothrt_tests PRIVATE host/sanitizer/resident_icd.cpp)
endif()
# LeakSanitizer (the sanitizer build) is told of the leaks inside Debian's
# uninstrumented libraries that the tests meet (tests/fuzz/lsan.supp);
# without LeakSanitizer the variable does nothing.
set(SMOOTHRT_LSAN_ENV "LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/tests/fuzz/lsan.supp")
# The fuzz targets replayed over their corpus: fuzz_replay.obj, fuzz_replay.scene,
# fuzz_replay.assimp.
add_subdirectory(tests/fuzz)
include(GoogleTest)
gtest_discover_tests(smoothrt_tests WORKING_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}
  DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 ENVIRONMENT "${SMOOTHRT_LSAN_ENV}")

# Conformance on whatever Vulkan device the machine has (lavapipe in CI): the
# whole suite, once plainly, once under the validation layer (which must
# print nothing), and once with buffers forced into 8192-element chunks so
# the split path is exercised on a small scene.
if(SMOOTHRT_VULKAN)
  file(GLOB SMOOTHRT_CONFORMANCE_SCENES CONFIGURE_DEPENDS scenes/conformance/*.json)
  add_test(NAME conformance.suite
    COMMAND smoothrt conform ${SMOOTHRT_CONFORMANCE_SCENES} --quiet
            --out-dir ${CMAKE_CURRENT_BINARY_DIR}/conform)
  add_test(NAME conformance.validation_layer
    COMMAND smoothrt conform ${SMOOTHRT_CONFORMANCE_SCENES} --quiet
            --out-dir ${CMAKE_CURRENT_BINARY_DIR}/conform-validation)
  set_tests_properties(conformance.validation_layer PROPERTIES
    ENVIRONMENT "SMOOTHRT_VALIDATION=1"
    FAIL_REGULAR_EXPRESSION "smoothrt: Vulkan |VUID")
  # Patch mode (issue 13): every scene again with the patches intersected
  # directly; then scenes of every kind under the validation layer and on the
  # imprecise device.
  add_test(NAME conformance.patches
    COMMAND smoothrt conform ${SMOOTHRT_CONFORMANCE_SCENES} --quiet --geometry patches
            --out-dir ${CMAKE_CURRENT_BINARY_DIR}/conform-patches)
  # A few scenes of every patch kind suffice for the imprecise device (the
  # sanitizer build runs these too, at a tenth of the speed).
  set(SMOOTHRT_PATCH_SCENES ${CMAKE_CURRENT_SOURCE_DIR}/scenes/conformance/mixed_auto.json
      ${CMAKE_CURRENT_SOURCE_DIR}/scenes/conformance/quad_bezier.json
      ${CMAKE_CURRENT_SOURCE_DIR}/scenes/conformance/tri_pn.json
      ${CMAKE_CURRENT_SOURCE_DIR}/scenes/conformance/ngons_nonquads.json
      ${CMAKE_CURRENT_SOURCE_DIR}/scenes/conformance/spp4_shadows_two_bounces.json)
  # The validation layer checks how the API is used, which a scene changes
  # through its pipeline variant and its buffers' sizes: these five meet every
  # kind of patch and a shaded multi-round frame; all 28 took 30 s of CI's
  # release tests (a pipeline a variant, 2-3 s each on lavapipe).
  add_test(NAME conformance.patches_validation_layer
    COMMAND smoothrt conform ${SMOOTHRT_PATCH_SCENES} --quiet --geometry patches
            --out-dir ${CMAKE_CURRENT_BINARY_DIR}/conform-patches-validation)
  set_tests_properties(conformance.patches_validation_layer PROPERTIES
    ENVIRONMENT "SMOOTHRT_VALIDATION=1"
    FAIL_REGULAR_EXPRESSION "smoothrt: Vulkan |VUID")
  add_test(NAME conformance.patches_imprecise_device
    COMMAND smoothrt conform ${SMOOTHRT_PATCH_SCENES} --quiet --bit-identical
            --geometry patches --out-dir ${CMAKE_CURRENT_BINARY_DIR}/conform-patches-imprecise)
  set_tests_properties(conformance.patches_imprecise_device PROPERTIES
    ENVIRONMENT "SMOOTHRT_VK_IMPRECISE=2;SMOOTHRT_VK_EXACT_CHECK=0")
  add_test(NAME conformance.patches_split_buffers
    COMMAND smoothrt conform ${CMAKE_CURRENT_SOURCE_DIR}/scenes/conformance/mixed_auto.json --quiet
            --geometry patches --out-dir ${CMAKE_CURRENT_BINARY_DIR}/conform-patches-split)
  set_tests_properties(conformance.patches_split_buffers PROPERTIES ENVIRONMENT "SMOOTHRT_VK_CHUNK_SHIFT=12")
  add_test(NAME conformance.split_buffers
    COMMAND smoothrt conform ${CMAKE_CURRENT_SOURCE_DIR}/scenes/conformance/quad_auto.json
            ${CMAKE_CURRENT_SOURCE_DIR}/scenes/conformance/spp4_shadows_two_bounces.json --quiet
            --bvh binary --out-dir ${CMAKE_CURRENT_BINARY_DIR}/conform-split)
  set_tests_properties(conformance.split_buffers PROPERTIES ENVIRONMENT "SMOOTHRT_VK_CHUNK_SHIFT=13")
  add_test(NAME conformance.split_wide_bvh
    COMMAND smoothrt conform ${CMAKE_CURRENT_SOURCE_DIR}/scenes/conformance/quad_auto.json --quiet
            --bvh wide --out-dir ${CMAKE_CURRENT_BINARY_DIR}/conform-split-wide)
  set_tests_properties(conformance.split_wide_bvh PROPERTIES ENVIRONMENT "SMOOTHRT_VK_CHUNK_SHIFT=12")
  # A device at Vulkan's minimum precision, stood in for by lavapipe with its
  # own division and sqrt made off by up to 2 ulp: exact kernel math (the
  # default) gives the CPU's bits on every scene; native math must differ.
  add_test(NAME conformance.imprecise_device_exact
    COMMAND smoothrt conform ${SMOOTHRT_CONFORMANCE_SCENES} --quiet --bit-identical
            --gpu-math exact --out-dir ${CMAKE_CURRENT_BINARY_DIR}/conform-imprecise-exact)
  add_test(NAME conformance.imprecise_device_native
    COMMAND smoothrt conform ${SMOOTHRT_CONFORMANCE_SCENES} --quiet --bit-identical
            --gpu-math native --out-dir ${CMAKE_CURRENT_BINARY_DIR}/conform-imprecise-native)
  set_tests_properties(conformance.imprecise_device_exact conformance.imprecise_device_native
    PROPERTIES ENVIRONMENT "SMOOTHRT_VK_IMPRECISE=2;SMOOTHRT_VK_EXACT_CHECK=0")
  set_tests_properties(conformance.imprecise_device_native PROPERTIES
    PASS_REGULAR_EXPRESSION "smoothrt: error: conformance failed")
  # The exact routines run their full path alone on a device of type cpu
  # (lavapipe) and check the device's own result first on a GPU
  # (kSpecExactCheck): the imprecise-device tests above pin the full path, these
  # the checked one, on the five scenes of every kind, as triangles and patches.
  add_test(NAME conformance.imprecise_device_exact_checked
    COMMAND smoothrt conform ${SMOOTHRT_PATCH_SCENES} --quiet --bit-identical
            --gpu-math exact --out-dir ${CMAKE_CURRENT_BINARY_DIR}/conform-imprecise-checked)
  add_test(NAME conformance.patches_imprecise_device_exact_checked
    COMMAND smoothrt conform ${SMOOTHRT_PATCH_SCENES} --quiet --bit-identical --geometry patches
            --gpu-math exact --out-dir ${CMAKE_CURRENT_BINARY_DIR}/conform-patches-imprecise-checked)
  set_tests_properties(conformance.imprecise_device_exact_checked
    conformance.patches_imprecise_device_exact_checked
    PROPERTIES ENVIRONMENT "SMOOTHRT_VK_IMPRECISE=2;SMOOTHRT_VK_EXACT_CHECK=1")
  add_test(NAME vulkan_tests.validation_layer
    COMMAND smoothrt_tests --gtest_filter=Vulkan*)
  # COST: the longest test (80 s of CI's 200), started first rather than last
  # where a fresh build has no timings to order by.
  set_tests_properties(vulkan_tests.validation_layer PROPERTIES COST 80
    ENVIRONMENT "SMOOTHRT_VALIDATION=1"
    FAIL_REGULAR_EXPRESSION "smoothrt: Vulkan |VUID")
endif()

# Splitting a render across machines (README "Splitting a render across
# machines"), label `cluster`: an 8-tile render on a real one-node Slurm
# cluster started on localhost (SKIPPED, exit 77, where its daemons cannot
# start), and the Kubernetes manifest parsed, checked and dry-run.
add_test(NAME cluster.slurm
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/cluster/slurm_local_test.sh
          $<TARGET_FILE:smoothrt> ${CMAKE_CURRENT_SOURCE_DIR})
add_test(NAME cluster.k8s_manifest
  COMMAND python3 ${CMAKE_CURRENT_SOURCE_DIR}/tests/cluster/check_k8s_manifest.py
          $<TARGET_FILE:smoothrt> ${CMAKE_CURRENT_SOURCE_DIR})
set_tests_properties(cluster.slurm cluster.k8s_manifest PROPERTIES
  LABELS cluster TIMEOUT 420 ENVIRONMENT "${SMOOTHRT_LSAN_ENV}")
set_tests_properties(cluster.slurm PROPERTIES SKIP_RETURN_CODE 77 RUN_SERIAL TRUE)

# The library from outside (README "Use it as a library", "Install"), label
# `install`: a consumer project and the README's examples against a
# `cmake --install` tree, the Debian package, the Python module's tests, and
# the README's examples kept equal to the files those tests run. The
# sanitizer build has no Python module and packages nothing: those tests say
# so and are skipped (exit 77).
if(SMOOTHRT_SANITIZE)
  set(SMOOTHRT_CONSUMER_FLAGS "-fsanitize=address,undefined")
endif()
add_test(NAME install.consumer
  COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/consumer_test.sh ${CMAKE_BINARY_DIR}
          ${CMAKE_CURRENT_SOURCE_DIR} ${Python3_EXECUTABLE} "${SMOOTHRT_CONSUMER_FLAGS}")
add_test(NAME install.cli_public_api
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/check_cli_public_api.py
          ${CMAKE_CURRENT_SOURCE_DIR} ${CMAKE_BINARY_DIR})
add_test(NAME install.readme_examples
  COMMAND ${Python3_EXECUTABLE} ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/check_readme_examples.py
          ${CMAKE_CURRENT_SOURCE_DIR})
if(TARGET smoothrt_python)
  add_test(NAME install.deb
    COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/tests/install/deb_test.sh ${CMAKE_BINARY_DIR}
            ${CMAKE_CURRENT_SOURCE_DIR} ${Python3_EXECUTABLE})
  add_test(NAME python.pytest
    COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
            ${CMAKE_CURRENT_SOURCE_DIR}/tests/python)
  set_tests_properties(python.pytest PROPERTIES ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SMOOTHRT_BINARY=$<TARGET_FILE:smoothrt>;SMOOTHRT_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}")
else()
  foreach(name install.deb python.pytest)
    add_test(NAME ${name} COMMAND sh -c
      "echo 'skipped: this build has no Python module (the sanitizer build leaves it out: python3 would need the sanitizer runtime preloaded)'; exit 77")
    set_tests_properties(${name} PROPERTIES SKIP_RETURN_CODE 77)
  endforeach()
endif()
set_tests_properties(install.consumer install.deb python.pytest install.readme_examples
  install.cli_public_api PROPERTIES LABELS install TIMEOUT 600)
set_tests_properties(install.consumer PROPERTIES ENVIRONMENT "${SMOOTHRT_LSAN_ENV}")

# --- micro-benchmarks (not part of ctest) -----------------------------------
if(SMOOTHRT_BENCHMARKS)
  find_package(benchmark QUIET)
  file(GLOB SMOOTHRT_BENCH_SOURCES CONFIGURE_DEPENDS tests/bench/*.cpp)
  if(benchmark_FOUND AND SMOOTHRT_BENCH_SOURCES)
    add_executable(smoothrt_microbench ${SMOOTHRT_BENCH_SOURCES})
    target_compile_options(smoothrt_microbench PRIVATE ${SMOOTHRT_WARNINGS})
    target_link_libraries(smoothrt_microbench PRIVATE benchmark::benchmark)
    smoothrt_link_internals(smoothrt_microbench)
    target_compile_definitions(smoothrt_microbench PRIVATE
      SMOOTHRT_SOURCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  endif()
endif()
