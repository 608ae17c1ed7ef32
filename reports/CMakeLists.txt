# reports/: HTML reports and dashboards, drawn by matplotlib from result files.
# The scripts run with SHOCKBENCH_PYTHON (default /usr/bin/python3, Debian's interpreter, which
# has python3-numpy, python3-matplotlib and python3-h5py; the first python3 on PATH may not).
set(SHOCKBENCH_PYTHON /usr/bin/python3 CACHE FILEPATH "Python with numpy, matplotlib and h5py")

# Python tests: run by SHOCKBENCH_PYTHON with reports/ on PYTHONPATH; matplotlib keeps its cache in
# the build tree so the tests never write to the home folder.
set(SHOCKBENCH_REPORTS_ENV "PYTHONPATH=${CMAKE_CURRENT_SOURCE_DIR}" "MPLBACKEND=Agg"
    "MPLCONFIGDIR=${CMAKE_CURRENT_BINARY_DIR}/matplotlib")

add_test(NAME reports_html COMMAND ${SHOCKBENCH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_report.py)
set_tests_properties(reports_html PROPERTIES LABELS unit TIMEOUT 600 ENVIRONMENT "${SHOCKBENCH_REPORTS_ENV}")

add_test(NAME reports_reading COMMAND ${SHOCKBENCH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_reading.py)
set_tests_properties(reports_reading PROPERTIES LABELS unit TIMEOUT 300 ENVIRONMENT "${SHOCKBENCH_REPORTS_ENV}")

# Renders the page in headless Chromium; skipped (exit 77) where Chromium is not installed.
add_test(NAME reports_html_chromium COMMAND ${SHOCKBENCH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_render_chromium.py)
set_tests_properties(reports_html_chromium PROPERTIES LABELS slow SKIP_RETURN_CODE 77 TIMEOUT 1200
                     ENVIRONMENT "${SHOCKBENCH_REPORTS_ENV}")

add_test(NAME reports_flow_contours COMMAND ${SHOCKBENCH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_flow_contours.py)
set_tests_properties(reports_flow_contours PROPERTIES LABELS unit TIMEOUT 300 ENVIRONMENT "${SHOCKBENCH_REPORTS_ENV}")

add_test(NAME reports_flow_studies COMMAND ${SHOCKBENCH_PYTHON} ${CMAKE_CURRENT_SOURCE_DIR}/tests/test_flow_studies.py)
set_tests_properties(reports_flow_studies PROPERTIES LABELS unit TIMEOUT 300 ENVIRONMENT "${SHOCKBENCH_REPORTS_ENV}")
