# verification/: cases, norms, convergence fits, gates and the `shockbench` program.
# The only folder that joins solver/ and reference/.
shockbench_library(shockbench_verification ${CMAKE_CURRENT_SOURCE_DIR})

# The case, variant and gate files, compiled in (regenerated when any of them changes).
file(GLOB embedded_inputs CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/cases/*.yaml
     ${CMAKE_CURRENT_SOURCE_DIR}/*.yaml)
set(embedded_cpp ${CMAKE_CURRENT_BINARY_DIR}/embedded_files.cpp)
string(REPLACE ";" "|" embedded_list "${embedded_inputs}")  # a shell would split on ';' 
add_custom_command(
  OUTPUT ${embedded_cpp}
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${embedded_cpp} -DBASE=${CMAKE_CURRENT_SOURCE_DIR}
          "-DINPUTS=${embedded_list}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  DEPENDS ${embedded_inputs} ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "Embedding case, variant and gate files" VERBATIM)
target_sources(shockbench_verification PRIVATE ${embedded_cpp})

# Provenance recorded in every output: the commit, read at every build (a commit read when
# CMake configured went stale with each commit built without configuring again), and the flags
# the hot loops were built with.
set(commit_header ${CMAKE_CURRENT_BINARY_DIR}/generated/shockbench_commit.hpp)
add_custom_target(shockbench_commit
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${commit_header} -DSOURCE_DIR=${PROJECT_SOURCE_DIR}
          -P ${PROJECT_SOURCE_DIR}/cmake/BuildCommit.cmake
  BYPRODUCTS ${commit_header} VERBATIM)
add_dependencies(shockbench_verification shockbench_commit)
target_include_directories(shockbench_verification PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
set(shockbench_flags "${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION} ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}} -fno-math-errno")
if(SHOCKBENCH_NATIVE)
  string(APPEND shockbench_flags " -march=native")
endif()
set_source_files_properties(${CMAKE_CURRENT_SOURCE_DIR}/src/config/build_info.cpp PROPERTIES
  COMPILE_DEFINITIONS "SHOCKBENCH_BUILD_FLAGS=\"${shockbench_flags}\"")
target_link_libraries(shockbench_verification PUBLIC shockbench_solver shockbench_reference
                      CLI11::CLI11 nlohmann_json::nlohmann_json yaml-cpp)

# The program: one file per command in app/src, on top of this library and perf/'s (record,
# compare, dashboard).
file(GLOB app_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/src/*.cpp)
add_executable(shockbench ${app_sources})
target_link_libraries(shockbench PRIVATE shockbench_verification shockbench_perf)
shockbench_warnings(shockbench)
# What `shockbench perf record` writes into each record about the build (the bench_* suites are
# built in the same tree with the same flags plus SHOCKBENCH_HOT_FLAGS), and where `shockbench
# perf` looks by default: the source tree (history, targets, reports/) and the Python
# interpreter of the reports (the same cache entry as in reports/, defined here too because this
# folder is configured first).
set(SHOCKBENCH_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with numpy, matplotlib and h5py")
string(TOUPPER "${CMAKE_BUILD_TYPE}" build_type_upper)
string(STRIP "${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${build_type_upper}}" record_cxx_flags)
list(JOIN SHOCKBENCH_HOT_FLAGS " " record_hot_flags)
target_compile_definitions(shockbench PRIVATE
  SHOCKBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  SHOCKBENCH_DEFAULT_PYTHON="${SHOCKBENCH_PYTHON}"
  SHOCKBENCH_CXX_COMPILER="${CMAKE_CXX_COMPILER_ID} ${CMAKE_CXX_COMPILER_VERSION}"
  SHOCKBENCH_BUILD_TYPE="${CMAKE_BUILD_TYPE}"
  SHOCKBENCH_CXX_FLAGS="${record_cxx_flags}"
  SHOCKBENCH_HOT_FLAGS="${record_hot_flags}")

shockbench_tests(verification ${CMAKE_CURRENT_SOURCE_DIR} shockbench_verification)
# The program's command-line tests (app/tests) run the built program; perf/'s test records make
# the history it reads.
shockbench_tests(app ${CMAKE_CURRENT_SOURCE_DIR}/app shockbench_verification shockbench_perf)
foreach(target IN ITEMS app_unit_tests app_regression_tests)
  if(TARGET ${target})
    target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/perf/tests)
  endif()
endforeach()
foreach(target IN ITEMS verification_unit_tests verification_accuracy_tests
               verification_regression_tests verification_slow_tests app_unit_tests
               app_regression_tests)
  if(TARGET ${target})
    add_dependencies(${target} shockbench)
    target_compile_definitions(${target} PRIVATE
                               SHOCKBENCH_EXE="$<TARGET_FILE:shockbench>"
                               SHOCKBENCH_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  endif()
endforeach()
# Slow gates with `ranks: K` make their runs under mpiexec (tests/support/gate_test.hpp).
if(SHOCKBENCH_MPI AND TARGET verification_slow_tests)
  target_compile_definitions(verification_slow_tests PRIVATE
                             SHOCKBENCH_MPIEXEC="${MPIEXEC_EXECUTABLE}")
endif()

# The decomposed runs against the serial one (app/tests/*_mpi.cpp): the tests start mpiexec
# themselves, so the executable is an ordinary one with label mpi.
if(SHOCKBENCH_MPI AND SHOCKBENCH_BUILD_TESTS)
  file(GLOB_RECURSE app_mpi_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/app/tests/*_mpi.cpp)
  add_executable(app_mpi_tests ${app_mpi_sources})
  target_include_directories(app_mpi_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/app/tests
                                                   ${PROJECT_SOURCE_DIR}/testing)
  target_link_libraries(app_mpi_tests PRIVATE nlohmann_json::nlohmann_json GTest::gtest GTest::gtest_main)
  shockbench_warnings(app_mpi_tests)
  add_dependencies(app_mpi_tests shockbench)
  target_compile_definitions(app_mpi_tests PRIVATE SHOCKBENCH_EXE="$<TARGET_FILE:shockbench>"
                             SHOCKBENCH_MPIEXEC="${MPIEXEC_EXECUTABLE}")
  set_target_properties(app_mpi_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  gtest_discover_tests(app_mpi_tests PROPERTIES LABELS mpi ENVIRONMENT OMP_NUM_THREADS=1
                       DISCOVERY_TIMEOUT 120 WORKING_DIRECTORY ${CMAKE_BINARY_DIR})
endif()
