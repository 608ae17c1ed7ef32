# perf/: the performance history library (records, noise-aware comparison, targets, the
# dashboard's data), its tests, and the Google Benchmark suites. Each folder
# perf/benchmarks/<suite>/ (*.cpp) is one executable bench_<suite> in build/<preset>/bin, e.g.
# bench_kernels, bench_neighbours, bench_reference.
shockbench_library(shockbench_perf ${CMAKE_CURRENT_SOURCE_DIR})
# verification: the child-process runner that starts the suites and git.
target_link_libraries(shockbench_perf PUBLIC shockbench_verification nlohmann_json::nlohmann_json
                      yaml-cpp)
shockbench_tests(perf ${CMAKE_CURRENT_SOURCE_DIR} shockbench_perf)
if(TARGET perf_unit_tests)
  target_compile_definitions(perf_unit_tests PRIVATE SHOCKBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endif()

if(NOT SHOCKBENCH_BUILD_PERF)
  return()
endif()
find_package(nanoflann REQUIRED)  # benchmarks only: the k-d tree the cell list is measured against
file(GLOB suite_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks/*)
foreach(dir ${suite_dirs})
  if(IS_DIRECTORY ${dir})
    get_filename_component(suite ${dir} NAME)
    file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)  # benchmarks/common/: headers only
    if(sources)
      add_executable(bench_${suite} ${sources})
      # shockbench_verification: the step and loops suites build their states from the case
      # files and variants as `shockbench run` does.
      target_link_libraries(bench_${suite} PRIVATE shockbench_verification shockbench_solver
                            shockbench_reference
                            benchmark::benchmark benchmark::benchmark_main nanoflann::nanoflann)
      target_include_directories(bench_${suite} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/benchmarks)
      shockbench_warnings(bench_${suite})
      shockbench_hot_target(bench_${suite})
      list(APPEND suite_files $<TARGET_FILE:bench_${suite}>)
    endif()
  endif()
endforeach()

# Every benchmark named in targets.yaml exists (a unit test: it only lists the benchmarks).
string(REPLACE ";" "|" suite_list "${suite_files}")
add_test(NAME perf.targets_name_existing_benchmarks
         COMMAND ${CMAKE_COMMAND} -DTARGETS=${CMAKE_CURRENT_SOURCE_DIR}/targets.yaml
                 "-DSUITES=${suite_list}" -P ${CMAKE_CURRENT_SOURCE_DIR}/check_targets.cmake)
set_tests_properties(perf.targets_name_existing_benchmarks PROPERTIES LABELS unit)
