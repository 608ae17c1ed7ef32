# ctest's package.external_project (cmake -P): installs BUILD_DIR into a fresh prefix, then
# configures, builds and tests EXAMPLE_DIR against that prefix alone (its judge gate passing, then
# failing with a gate it cannot meet), runs the installed program and imports the installed Python
# module, judge included. Each step's failure stops the test with its output.
file(REMOVE_RECURSE ${WORK_DIR})
set(prefix ${WORK_DIR}/prefix)
set(example_build ${WORK_DIR}/example-build)

function(step what)
  execute_process(COMMAND ${ARGN} RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
  message("${out}")
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "package test: ${what} failed (${status})")
  endif()
endfunction()

step("install" ${CMAKE_COMMAND} --install ${BUILD_DIR} --prefix ${prefix})
# No package registry and no paths but the prefix: the example must not find the build tree.
step("configure the example" ${CMAKE_COMMAND} -S ${EXAMPLE_DIR} -B ${example_build} -G ${GENERATOR}
     -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX_COMPILER} -DCMAKE_C_COMPILER=${C_COMPILER}
     -DCMAKE_PREFIX_PATH=${prefix} -DCMAKE_FIND_USE_PACKAGE_REGISTRY=OFF
     -DCMAKE_COMPILE_WARNING_AS_ERROR=ON)
file(STRINGS ${example_build}/CMakeCache.txt found REGEX "^ShockBench_DIR:")
if(NOT found MATCHES "=${prefix}/")
  message(FATAL_ERROR "package test: the example found ShockBench outside the prefix: ${found}")
endif()
step("build the example" ${CMAKE_COMMAND} --build ${example_build})
step("test the example" ${CTEST} --test-dir ${example_build} -V)
# The example's judge gate can fail: held to a shock position closer than its particles can place
# it, the same ctest must fail on that gate (a FAIL row, so the judge ran and judged, exit 1).
set(tight_gates ${WORK_DIR}/too_tight_gates.yaml)
file(WRITE ${tight_gates} "- id: too-tight-shock-position\n  case: sod\n  dim: 1\n"
     "  resolution: 400\n  quantity: metric\n  metric: shock_position_error\n"
     "  absolute: true\n  max: 1.0e-4\n"
     "  reason: \"tighter than half a particle spacing allows: must fail\"\n")
step("configure the example with a gate it cannot meet" ${CMAKE_COMMAND} -S ${EXAMPLE_DIR}
     -B ${example_build} -DSOD_GATES=${tight_gates})
execute_process(COMMAND ${CTEST} --test-dir ${example_build} -V -R "^sod\\.judge_gates$"
                RESULT_VARIABLE status OUTPUT_VARIABLE out ERROR_VARIABLE out)
message("${out}")
if(status EQUAL 0 OR NOT out MATCHES "FAIL +too-tight-shock-position")
  message(FATAL_ERROR "package test: the example's judge gate did not fail on a gate it cannot "
                      "meet (ctest status ${status})")
endif()
step("run the installed program" ${prefix}/bin/shockbench reference check)
if(WITH_PYTHON)
  # Lines, not semicolons, in the code: a semicolon would split the list of arguments.
  set(code "import shockbench, sys\n"
           "assert shockbench.__file__.startswith(sys.argv[1]), shockbench.__file__\n"
           "rho = shockbench.noh(geometry='cylindrical', gamma=5/3, t=0.6, r=[0.1])['rho_shock']\n"
           "assert rho == 16, rho\n"
           "errors = shockbench.judge(sys.argv[2], case='sod')['errors']\n"
           "L1 = [e['L1'] for e in errors if e['field'] == 'rho']\n"
           "assert L1 == [0.0, 0.0], L1\n"
           "print('installed module', shockbench.__file__, 'Noh 2D rho2 =', rho,\n"
           "      'judge of the example snapshot: rho L1 =', L1)\n")
  string(JOIN "" code ${code})
  step("import the installed module" ${CMAKE_COMMAND} -E env PYTHONPATH=${prefix}/${PYTHON_DIR}
       ${PYTHON} -c ${code} ${prefix}/ ${example_build}/sod_t0.2.h5)
endif()
