# perf/: Google Benchmark suites. Each folder perf/<suite>/ (*.cpp) is one executable
# bench_<suite> in build/<preset>/bin, e.g. bench_kernels, bench_neighbours, bench_reference.
find_package(nanoflann REQUIRED)  # benchmarks only: the k-d tree the cell list is measured against
file(GLOB suite_dirs LIST_DIRECTORIES true CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*)
foreach(dir ${suite_dirs})
  if(IS_DIRECTORY ${dir})
    get_filename_component(suite ${dir} NAME)
    file(GLOB sources CONFIGURE_DEPENDS ${dir}/*.cpp)  # perf/common/: headers only
    if(sources)
      add_executable(bench_${suite} ${sources})
      # shockbench_verification: the step and loops suites build their states from the case
      # files and variants as `shockbench run` does.
      target_link_libraries(bench_${suite} PRIVATE shockbench_verification shockbench_solver
                            shockbench_reference
                            benchmark::benchmark benchmark::benchmark_main nanoflann::nanoflann)
      target_include_directories(bench_${suite} PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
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
