cmake_minimum_required(VERSION 3.25)
project(ShockBench VERSION 0.1.0 DESCRIPTION "Verification and benchmarking harness for SPH on shock waves"
        LANGUAGES C CXX) # C: FindHDF5 probes with a C compiler

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
set(CMAKE_RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/bin)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(SHOCKBENCH_NATIVE "Tune for the build machine's CPU (-march=native); results and timings are
  only compared on one machine kind, and AVX2/FMA are what makes the pair loops fast" ON)
option(SHOCKBENCH_BUILD_PERF "Build the Google Benchmark suites in perf/" ON)
option(SHOCKBENCH_BUILD_TESTS "Build the test executables" ON)
option(SHOCKBENCH_MPI "Decompose runs and spread suites over MPI ranks (Open MPI)" ON)
option(SHOCKBENCH_FUZZ "Build the libFuzzer executables of testing/fuzz (clang; the fuzz preset)" OFF)

find_package(GSL REQUIRED)
find_package(Eigen3 3.4 REQUIRED NO_MODULE)
if(SHOCKBENCH_MPI)
  # The MPI flavour of HDF5 (libhdf5-openmpi-dev), so that the ranks of a decomposed run write
  # one snapshot together; a plain run opens files with it as with the serial library.
  set(HDF5_PREFER_PARALLEL TRUE)
endif()
find_package(HDF5 REQUIRED COMPONENTS C)
find_package(OpenMP REQUIRED COMPONENTS CXX)
find_package(CLI11 REQUIRED)
find_package(nlohmann_json 3.10 REQUIRED)
find_package(yaml-cpp REQUIRED)
if(SHOCKBENCH_MPI)
  find_package(MPI REQUIRED COMPONENTS C)
endif()
if(SHOCKBENCH_BUILD_TESTS)
  find_package(GTest REQUIRED)
endif()
if(SHOCKBENCH_BUILD_PERF)
  find_package(benchmark REQUIRED)
endif()

if(SHOCKBENCH_NATIVE)
  # Every target, not only the hot ones: Eigen's layout of fixed-size types follows the
  # instruction set, and the libraries, tests and benchmarks pass them to each other.
  add_compile_options(-march=native)
endif()
include(cmake/ShockBench.cmake)
include(GoogleTest)
enable_testing()

add_subdirectory(reference)
add_subdirectory(solver)
add_subdirectory(verification)
add_subdirectory(perf)
add_subdirectory(reports)
add_subdirectory(python)
add_subdirectory(testing/fuzz)
include(cmake/ShockBenchInstall.cmake) # install rules and the package test, once every target exists

# The module graph drawn from the includes: arrows only inward, no cycles (docs/architecture.md).
add_test(NAME layout.includes_point_inward
         COMMAND ${SHOCKBENCH_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check-includes ${PROJECT_SOURCE_DIR})
set_tests_properties(layout.includes_point_inward PROPERTIES LABELS unit)
# The check itself can fail: a fixture with a cycle and an outward arrow must be refused.
add_test(NAME layout.include_check_refuses_a_cycle
         COMMAND ${SHOCKBENCH_PYTHON} ${PROJECT_SOURCE_DIR}/scripts/check-includes
                 ${PROJECT_SOURCE_DIR}/testing/include-check)
set_tests_properties(layout.include_check_refuses_a_cycle PROPERTIES LABELS unit WILL_FAIL TRUE)
