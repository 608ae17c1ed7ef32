# Fuzzing the readers of untrusted input. The harnesses (targets/) are built in every build and
# replayed over the committed corpora by a unit test; the fuzz preset (clang, libFuzzer, ASan and
# UBSan) builds one fuzzer per harness, run by scripts/fuzz and by slow-labelled tests.
add_library(shockbench_fuzz_targets STATIC targets/fuzz_targets.cpp)
target_include_directories(shockbench_fuzz_targets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shockbench_fuzz_targets PUBLIC shockbench_perf shockbench_verification
                      shockbench_solver)
shockbench_warnings(shockbench_fuzz_targets)

if(SHOCKBENCH_BUILD_TESTS)
  add_executable(fuzz_corpus_tests corpus_replay_test.cpp)
  target_link_libraries(fuzz_corpus_tests PRIVATE shockbench_fuzz_targets GTest::gtest
                        GTest::gtest_main)
  target_compile_definitions(fuzz_corpus_tests PRIVATE
                             SHOCKBENCH_FUZZ_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
  shockbench_warnings(fuzz_corpus_tests)
  set_target_properties(fuzz_corpus_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(fuzz_corpus_tests PROPERTIES LABELS unit ENVIRONMENT OMP_NUM_THREADS=1
                       DISCOVERY_TIMEOUT 120 WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endif()

if(SHOCKBENCH_FUZZ)
  foreach(target case_file gates_file set_override positions snapshot perf_record)
    add_executable(fuzz_${target} fuzz_main.cpp)
    target_compile_definitions(fuzz_${target} PRIVATE SHOCKBENCH_FUZZ_TARGET=${target})
    target_compile_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
    target_link_libraries(fuzz_${target} PRIVATE shockbench_fuzz_targets)
    shockbench_warnings(fuzz_${target})
    # One minute each from the committed seeds; new inputs go to the build tree's corpus.
    set(work ${CMAKE_BINARY_DIR}/fuzz-corpus/${target})
    file(MAKE_DIRECTORY ${work} ${CMAKE_BINARY_DIR}/fuzz-findings)
    add_test(NAME fuzz.${target}
             COMMAND fuzz_${target} -max_total_time=60 -timeout=10 -rss_limit_mb=2048
                     -artifact_prefix=${CMAKE_BINARY_DIR}/fuzz-findings/${target}-
                     ${work} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${target})
    set_tests_properties(fuzz.${target} PROPERTIES LABELS slow TIMEOUT 300 ENVIRONMENT
                         LSAN_OPTIONS=suppressions=${CMAKE_CURRENT_SOURCE_DIR}/lsan.supp)
  endforeach()
endif()
