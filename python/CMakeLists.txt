# python/: the `shockbench` Python module (pybind11) over shockbench_reference, built for
# SHOCKBENCH_PYTHON (Debian's /usr/bin/python3, which has numpy; the first python3 on PATH may
# not). Installed by cmake/ShockBenchInstall.cmake.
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

# NO_EXTRAS: no link-time optimisation or stripping, which buy nothing for one small file.
pybind11_add_module(shockbench_python MODULE NO_EXTRAS src/module.cpp)
set_target_properties(shockbench_python PROPERTIES OUTPUT_NAME shockbench
                      LIBRARY_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR}/python)
target_compile_definitions(shockbench_python PRIVATE SHOCKBENCH_VERSION="${PROJECT_VERSION}")
target_link_libraries(shockbench_python PRIVATE shockbench_reference)
shockbench_warnings(shockbench_python)
# The module is a shared object, and a static library linked into one must be position-independent;
# no one interposes the library's functions, so GCC may still inline them as in the executables.
set_target_properties(shockbench_reference PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_compile_options(shockbench_reference PRIVATE -fno-semantic-interposition)

if(SHOCKBENCH_BUILD_TESTS)
  # Values against the program's JSON (`shockbench reference ... --format json`, bit for bit) and
  # the published tables; the module is imported from the build tree.
  add_test(NAME python.reference COMMAND ${SHOCKBENCH_PYTHON}
           ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_reference.py)
  set_tests_properties(python.reference PROPERTIES LABELS unit TIMEOUT 300 ENVIRONMENT
    "PYTHONPATH=${CMAKE_BINARY_DIR}/python;SHOCKBENCH_EXE=$<TARGET_FILE:shockbench>")
endif()
