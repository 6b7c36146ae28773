# Fuzz targets (README, "Fuzzing"). Each target's source is built two ways:
#  - SMOOTHRT_FUZZ=ON (clang): a libFuzzer executable, <name>_fuzz, with ASan
#    and UBSan, to run for as long as one likes;
#  - otherwise: <name>_fuzz_replay, the same LLVMFuzzerTestOneInput behind
#    replay_main.cpp, which ctest runs over the committed corpus
#    (fuzz_replay.obj, fuzz_replay.scene, fuzz_replay.assimp) in a few seconds.
set(SMOOTHRT_FUZZ_TARGETS obj_pipeline scene assimp_import)
set(SMOOTHRT_FUZZ_CORPUS_obj_pipeline obj)
set(SMOOTHRT_FUZZ_CORPUS_scene scene)
set(SMOOTHRT_FUZZ_CORPUS_assimp_import assimp)

foreach(name IN LISTS SMOOTHRT_FUZZ_TARGETS)
  set(corpus ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${SMOOTHRT_FUZZ_CORPUS_${name}})
  if(SMOOTHRT_FUZZ)
    add_executable(${name}_fuzz ${name}_fuzz.cpp)
    target_link_options(${name}_fuzz PRIVATE -fsanitize=fuzzer)
    set(target ${name}_fuzz)
  else()
    add_executable(${name}_fuzz_replay ${name}_fuzz.cpp replay_main.cpp)
    set(target ${name}_fuzz_replay)
    add_test(NAME fuzz_replay.${SMOOTHRT_FUZZ_CORPUS_${name}} COMMAND ${target} ${corpus})
    set_tests_properties(fuzz_replay.${SMOOTHRT_FUZZ_CORPUS_${name}} PROPERTIES TIMEOUT 120
      ENVIRONMENT "${SMOOTHRT_LSAN_ENV}")
  endif()
  target_compile_options(${target} PRIVATE ${SMOOTHRT_WARNINGS})
  smoothrt_link_internals(${target})
endforeach()
