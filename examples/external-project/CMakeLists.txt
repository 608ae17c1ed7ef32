# A project outside the ShockBench tree that uses the installed package only:
#   cmake -S . -B build -DCMAKE_PREFIX_PATH=<ShockBench prefix> && cmake --build build &&
#   ctest --test-dir build
# It samples the exact Sod solution with ShockBench::reference, writes it as particles into a
# snapshot with ShockBench::solver, and its tests read the snapshot back and compare, and gate it
# by the installed `shockbench judge`.
cmake_minimum_required(VERSION 3.25)
project(ShockBenchExternalExample LANGUAGES C CXX) # C: ShockBench's Config finds HDF5, which probes with it

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(ShockBench 0.1 REQUIRED)

# ShockBench::solver brings its own compile options (-march=native when the package has it).
add_executable(write_sod_snapshot src/write_sod_snapshot.cpp)
target_link_libraries(write_sod_snapshot PRIVATE ShockBench::reference ShockBench::solver)
add_executable(check_sod_snapshot src/check_sod_snapshot.cpp)
target_link_libraries(check_sod_snapshot PRIVATE ShockBench::reference ShockBench::solver)
foreach(target IN ITEMS write_sod_snapshot check_sod_snapshot)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Wpedantic)
endforeach()

enable_testing()
set(snapshot ${CMAKE_CURRENT_BINARY_DIR}/sod_t0.2.h5)
add_test(NAME sod.write_snapshot COMMAND write_sod_snapshot ${snapshot})
set_tests_properties(sod.write_snapshot PROPERTIES FIXTURES_SETUP sod_snapshot)
add_test(NAME sod.snapshot_matches_exact_solution COMMAND check_sod_snapshot ${snapshot})
set_tests_properties(sod.snapshot_matches_exact_solution PROPERTIES FIXTURES_REQUIRED sod_snapshot)

# ---- Gate by `shockbench judge` -------------------------------------------------------------
# The installed program judges the snapshot against ShockBench's exact Sod solution and holds it
# to this project's bounds (SOD_GATES, in the format of ShockBench's verification/gates.yaml): a
# failing gate fails the test (exit status 1), and so does bad input (2).
set(SOD_GATES ${CMAKE_CURRENT_SOURCE_DIR}/sod_gates.yaml CACHE FILEPATH
    "The gates shockbench judge holds the Sod snapshot to")
add_test(NAME sod.judge_gates
         COMMAND ShockBench::shockbench judge ${snapshot} --case sod --gates ${SOD_GATES}
                 --out ${CMAKE_CURRENT_BINARY_DIR}/judge)
set_tests_properties(sod.judge_gates PROPERTIES FIXTURES_REQUIRED sod_snapshot)
