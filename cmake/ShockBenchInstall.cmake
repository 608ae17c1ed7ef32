# The installed package (`cmake --install build/release --prefix P`): the program, the libraries
# shockbench_reference and shockbench_solver with their public headers, the Python module, and
# ShockBenchConfig.cmake so that find_package(ShockBench) gives ShockBench::reference,
# ShockBench::solver and ShockBench::shockbench (the program). Included last by the top-level
# CMakeLists, once every target exists.
include(GNUInstallDirs)
include(CMakePackageConfigHelpers)

set(SHOCKBENCH_INSTALL_CMAKEDIR ${CMAKE_INSTALL_LIBDIR}/cmake/ShockBench CACHE STRING
    "Where ShockBenchConfig.cmake is installed, relative to the prefix")
# Debian's interpreters look in /usr/lib/python3/dist-packages; other prefixes need PYTHONPATH.
set(SHOCKBENCH_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Where the shockbench Python module is installed, relative to the prefix")

set_target_properties(shockbench_reference PROPERTIES EXPORT_NAME reference)
set_target_properties(shockbench_solver PROPERTIES EXPORT_NAME solver)
if(SHOCKBENCH_NATIVE)
  # Eigen lays out fixed-size types by the instruction set, so code that includes the solver's
  # headers must be compiled for the CPU the library was built for (the build tree already is).
  target_compile_options(shockbench_solver INTERFACE $<INSTALL_INTERFACE:-march=native>)
endif()

install(TARGETS shockbench_reference shockbench_solver shockbench EXPORT ShockBenchTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(DIRECTORY ${PROJECT_SOURCE_DIR}/reference/include/ ${PROJECT_SOURCE_DIR}/solver/include/
        DESTINATION ${CMAKE_INSTALL_INCLUDEDIR} FILES_MATCHING PATTERN "*.hpp")
if(TARGET shockbench_python)
  install(TARGETS shockbench_python LIBRARY DESTINATION ${SHOCKBENCH_PYTHON_INSTALL_DIR})
endif()

install(EXPORT ShockBenchTargets NAMESPACE ShockBench:: DESTINATION ${SHOCKBENCH_INSTALL_CMAKEDIR})
configure_package_config_file(${PROJECT_SOURCE_DIR}/cmake/ShockBenchConfig.cmake.in
  ${PROJECT_BINARY_DIR}/package/ShockBenchConfig.cmake
  INSTALL_DESTINATION ${SHOCKBENCH_INSTALL_CMAKEDIR}
  PATH_VARS SHOCKBENCH_PYTHON_INSTALL_DIR)
# 0.x: a minor version may change the interface.
write_basic_package_version_file(${PROJECT_BINARY_DIR}/package/ShockBenchConfigVersion.cmake
  COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/package/ShockBenchConfig.cmake
              ${PROJECT_BINARY_DIR}/package/ShockBenchConfigVersion.cmake
        DESTINATION ${SHOCKBENCH_INSTALL_CMAKEDIR})

if(SHOCKBENCH_BUILD_TESTS)
  # Installs the build into a fresh prefix, then configures, builds and tests
  # examples/external-project against that prefix alone, and imports the installed Python module.
  add_test(NAME package.external_project
           COMMAND ${CMAKE_COMMAND} -DBUILD_DIR=${PROJECT_BINARY_DIR}
                   -DWORK_DIR=${PROJECT_BINARY_DIR}/package-test
                   -DEXAMPLE_DIR=${PROJECT_SOURCE_DIR}/examples/external-project
                   -DGENERATOR=${CMAKE_GENERATOR} -DCTEST=${CMAKE_CTEST_COMMAND}
                   -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                   -DC_COMPILER=${CMAKE_C_COMPILER} -DPYTHON=${SHOCKBENCH_PYTHON}
                   -DPYTHON_DIR=${SHOCKBENCH_PYTHON_INSTALL_DIR}
                   -DWITH_PYTHON=$<TARGET_EXISTS:shockbench_python>
                   -P ${PROJECT_SOURCE_DIR}/cmake/TestInstalledPackage.cmake)
  set_tests_properties(package.external_project PROPERTIES LABELS regression TIMEOUT 900)
endif()
