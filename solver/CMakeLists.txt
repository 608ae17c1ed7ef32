# solver/: the SPH library. Depends on Eigen, HDF5 and OpenMP; never includes reference/.
shockbench_library(shockbench_solver ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(shockbench_solver PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX hdf5::hdf5)
# MPI stays inside solver/src/parallel: no public header includes mpi.h. Parallel HDF5's hdf5.h
# does, so with it the users of hdf5.h need MPI's headers (and only its C API).
if(SHOCKBENCH_MPI)
  if(HDF5_IS_PARALLEL)
    target_link_libraries(shockbench_solver PUBLIC MPI::MPI_C)
    target_compile_definitions(shockbench_solver PUBLIC OMPI_SKIP_MPICXX=1 MPICH_SKIP_MPICXX=1)
  else()
    target_link_libraries(shockbench_solver PRIVATE MPI::MPI_C)
  endif()
  target_compile_definitions(shockbench_solver PRIVATE SHOCKBENCH_HAVE_MPI=1)
else()
  target_compile_definitions(shockbench_solver PRIVATE SHOCKBENCH_HAVE_MPI=0)
endif()
shockbench_tests(solver ${CMAKE_CURRENT_SOURCE_DIR} shockbench_solver)

# Tests across real MPI ranks (tests/**/*_mpi.cpp, one executable with its own main), run by ctest
# through mpiexec on 1 to 4 ranks, oversubscribed: label mpi.
if(SHOCKBENCH_MPI AND SHOCKBENCH_BUILD_TESTS)
  file(GLOB_RECURSE mpi_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/tests/*_mpi.cpp)
  add_executable(solver_mpi_tests ${mpi_sources})
  target_include_directories(solver_mpi_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/tests
                                                      ${PROJECT_SOURCE_DIR}/testing)
  target_link_libraries(solver_mpi_tests PRIVATE shockbench_solver GTest::gtest)
  shockbench_warnings(solver_mpi_tests)
  set_target_properties(solver_mpi_tests PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/tests)
  foreach(ranks 1 2 3 4)
    add_test(NAME mpi.solver.ranks${ranks}
             COMMAND ${MPIEXEC_EXECUTABLE} --allow-run-as-root --oversubscribe ${MPIEXEC_NUMPROC_FLAG}
                     ${ranks} $<TARGET_FILE:solver_mpi_tests>)
    set_tests_properties(mpi.solver.ranks${ranks} PROPERTIES LABELS mpi ENVIRONMENT OMP_NUM_THREADS=1
                         TIMEOUT 300)
  endforeach()
endif()
