# Python verification tests of validation/ (exact solutions, comparison scripts, report
# generator).  They never run the solver; they need /usr/bin/python3 with numpy and
# matplotlib (Debian: python3-numpy python3-matplotlib python3-yaml).
set(ARMANDO_VALIDATION_PYTHON /usr/bin/python3 CACHE FILEPATH "Python used by the validation scripts")
set(_val "${CMAKE_SOURCE_DIR}/validation")
add_test(NAME validation_exact_riemann
         COMMAND ${ARMANDO_VALIDATION_PYTHON} ${_val}/riemann/test_exact_riemann.py)
add_test(NAME validation_sedov_exact
         COMMAND ${ARMANDO_VALIDATION_PYTHON} ${_val}/sedov/test_sedov_exact.py)
add_test(NAME validation_compare_scripts
         COMMAND ${ARMANDO_VALIDATION_PYTHON} ${_val}/selftest/test_compare_scripts.py)
set_tests_properties(validation_exact_riemann validation_sedov_exact validation_compare_scripts
  PROPERTIES LABELS validation-quick TIMEOUT 300
             ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
