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
add_test(NAME validation_thermal_shock_selftest
         COMMAND ${ARMANDO_VALIDATION_PYTHON} ${_val}/thermal_shock/test_compare_thermal_shock.py)
set_tests_properties(validation_exact_riemann validation_sedov_exact validation_compare_scripts
                     validation_thermal_shock_selftest
  PROPERTIES LABELS validation-quick TIMEOUT 300
             ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")

# Solver runs of the validation cases and their comparison with the exact solutions.  Each
# case: clean its output folder, run armando, then compare (the fixtures order the three
# and make `ctest -R compare` run what it needs).  The runs write into the build tree, where
# validation/report.py then collects them (its case names: sod, sedov2d).
set(_valout "${CMAKE_BINARY_DIR}/validation")
function(armando_validation_case name config label)
  add_test(NAME validation_${name}_clean
           COMMAND ${CMAKE_COMMAND} -E rm -rf "${_valout}/${name}")
  add_test(NAME validation_${name}_run
           COMMAND $<TARGET_FILE:armando> run "${CMAKE_SOURCE_DIR}/configs/${config}"
                   --output "${_valout}/${name}")
  add_test(NAME validation_${name}_compare COMMAND ${ARMANDO_VALIDATION_PYTHON} ${ARGN})
  # The comparison plot is part of the result: its absence is a failure of its own.
  add_test(NAME validation_${name}_plot
           COMMAND ${ARMANDO_VALIDATION_PYTHON} -c
                   "import os,sys; p=sys.argv[1]; sys.exit(0 if os.path.getsize(p) > 1000 else 1)"
                   "${_valout}/${name}/${name}.png")
  set_tests_properties(validation_${name}_clean PROPERTIES FIXTURES_SETUP ${name}_clean)
  set_tests_properties(validation_${name}_run PROPERTIES
    FIXTURES_REQUIRED ${name}_clean FIXTURES_SETUP ${name}_run)
  set_tests_properties(validation_${name}_compare PROPERTIES
    FIXTURES_REQUIRED "${name}_clean;${name}_run" FIXTURES_SETUP ${name}_compare)
  set_tests_properties(validation_${name}_plot PROPERTIES
    FIXTURES_REQUIRED "${name}_run;${name}_compare")
  set_tests_properties(validation_${name}_clean validation_${name}_run validation_${name}_compare
                       validation_${name}_plot
    PROPERTIES LABELS ${label} TIMEOUT 600 ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")
endfunction()

armando_validation_case(sod sod.yaml validation-quick
  ${_val}/sod/compare_sod.py "${_valout}/sod/sod_000040.csv" --t 0.2
  --max-mean-rho-error 1.2e-2 --plot "${_valout}/sod/sod.png" --json "${_valout}/sod/sod.json"
  --case sod)
# 10,000 particles x 2,000 steps: 330 s on the 2 shared cores, so not in the quick set.
armando_validation_case(sedov2d sedov_2d.yaml validation
  ${_val}/sedov/compare_sedov.py "${_valout}/sedov2d/sedov2d_002000.csv" --t 0.1 --E 1.0
  --rho0 1.0 --gamma 1.4 --dim 2 --max-shock-radius-error 0.05
  --plot "${_valout}/sedov2d/sedov2d.png" --json "${_valout}/sedov2d/sedov2d.json"
  --case sedov2d)

# Planar thermal shock in mercury: 1,200 particles x 1,000 steps, a few seconds.
armando_validation_case(thermal_shock_1d thermal_shock_1d.yaml validation-quick
  ${_val}/thermal_shock/compare_thermal_shock.py
  "${_valout}/thermal_shock_1d/thermal_shock_1d_000500.csv"
  "${_valout}/thermal_shock_1d/thermal_shock_1d_001000.csv" --t 5e-6 1e-5
  --plot "${_valout}/thermal_shock_1d/thermal_shock_1d.png"
  --json "${_valout}/thermal_shock_1d/thermal_shock_1d.json" --case thermal_shock_1d)
# 1,200 particles are too few to share among threads: on busy shared cores the per-loop
# synchronisation of two threads took 56 s, one thread 2 s.
set_tests_properties(validation_thermal_shock_1d_run PROPERTIES ENVIRONMENT "OMP_NUM_THREADS=1")

# The report over the runs above (no new runs: it reads their snapshots). It needs the Sod
# run; the Sedov case is included when its (slow, label validation) run has been made,
# else it is listed "not run". A case that ran and fails its tolerance fails this test.
add_test(NAME validation_report
         COMMAND ${ARMANDO_VALIDATION_PYTHON} ${_val}/report.py --cases ${_val}/cases.yaml
                 --no-run --runs "${_valout}" --out "${_valout}/report")
set_tests_properties(validation_report PROPERTIES
  FIXTURES_REQUIRED "sod_run;thermal_shock_1d_run" LABELS validation-quick TIMEOUT 300
  # When the slow Sedov run is part of the same ctest call, wait for it (DEPENDS orders
  # without pulling it into a quick run): a half-finished run would be read as a failure.
  DEPENDS "validation_sedov2d_run;validation_sedov2d_compare"
  ENVIRONMENT "PYTHONDONTWRITEBYTECODE=1;MPLBACKEND=Agg")

# Thermal shock from a FLUKA binning (configs/thermal_shock_fluka_1d.yaml): 1000 particles,
# 500 steps, about a second.
armando_validation_case(thermal_shock_fluka thermal_shock_fluka_1d.yaml validation-quick
  ${_val}/thermal_shock_fluka/compare_thermal_shock_fluka.py
  "${_valout}/thermal_shock_fluka/thermal_shock_fluka_000050.csv"
  "${_valout}/thermal_shock_fluka/thermal_shock_fluka_000500.csv"
  --t-early 1e-6 --t-late 1e-5 --t-deposit 1e-7 --de 100 --a 0.01 --h 1.3e-4 --tolerance 0.05
  --plot "${_valout}/thermal_shock_fluka/thermal_shock_fluka.png"
  --json "${_valout}/thermal_shock_fluka/thermal_shock_fluka.json" --case thermal_shock_fluka)
