# python/: the `shockbench` Python module (pybind11) over shockbench_reference and
# shockbench_verification, built for SHOCKBENCH_PYTHON (Debian's /usr/bin/python3, which has
# numpy; the first python3 on PATH may not). Installed by cmake/ShockBenchInstall.cmake.
set(SHOCKBENCH_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with numpy, matplotlib and h5py")
option(SHOCKBENCH_BUILD_PYTHON "Build the shockbench Python module (pybind11)" ON)
if(NOT SHOCKBENCH_BUILD_PYTHON)
  return()
endif()
if(CMAKE_CXX_FLAGS MATCHES "-fsanitize")
  # An interpreter that was not built with the sanitizers cannot load a module that was.
  message(STATUS "python/: the Python module is not built with sanitizers")
  return()
endif()

set(Python_EXECUTABLE ${SHOCKBENCH_PYTHON})
find_package(Python 3 REQUIRED COMPONENTS Interpreter Development.Module)
find_package(pybind11 2.6 CONFIG REQUIRED)

# NO_EXTRAS: no link-time optimisation or stripping, which buy nothing for two small files.
pybind11_add_module(shockbench_python MODULE NO_EXTRAS src/module.cpp src/judge.cpp)
set_target_properties(shockbench_python PROPERTIES OUTPUT_NAME shockbench
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_compile_definitions(shockbench_python PRIVATE SHOCKBENCH_VERSION="${PROJECT_VERSION}")
# judge() is the program's own judging code (verification/src/judge), so the module links that
# library, and with it the solver's.
target_link_libraries(shockbench_python PRIVATE shockbench_reference shockbench_verification)
shockbench_warnings(shockbench_python)
# The module is a shared object, and a static library linked into one must be position-independent;
# no one interposes the libraries' functions, so GCC may still inline them as in the executables.
foreach(library IN ITEMS shockbench_reference shockbench_solver shockbench_verification)
  set_target_properties(${library} PROPERTIES POSITION_INDEPENDENT_CODE ON)
  target_compile_options(${library} PRIVATE -fno-semantic-interposition)
endforeach()

if(SHOCKBENCH_BUILD_TESTS)
  # Values against the program's JSON (`shockbench reference ... --format json`, bit for bit) and
  # the published tables; the module is imported from the build tree.
  add_test(NAME python.reference COMMAND ${SHOCKBENCH_PYTHON}
           ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_reference.py)
  set_tests_properties(python.reference PROPERTIES LABELS unit TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SHOCKBENCH_EXE=$<TARGET_FILE:shockbench>")
  # judge against the program's errors.json and metrics.json (bit for bit), arrays against files,
  # known offsets of the exact solution, and bad input against the program's messages.
  add_test(NAME python.judge COMMAND ${SHOCKBENCH_PYTHON}
           ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_judge.py)
  set_tests_properties(python.judge PROPERTIES LABELS unit TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SHOCKBENCH_EXE=$<TARGET_FILE:shockbench>;OMP_NUM_THREADS=1")
endif()
