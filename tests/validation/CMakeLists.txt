# The reduced validation suite: smaller columns, one seed, physics asserted
# (validation/validate.py lists each check); the full suite is `sinterbed validate --full`.
# COST (seconds on one core of a 2 GHz first-generation Zen, 2026-12-21) makes `ctest -j`
# start these two first: started last, as CTest does without a cost, they ran alone at the end
# of a CI run while the other core idled.
foreach(suite_cost "glass-beads;1750" "calibration;1840")
  list(GET suite_cost 0 suite)
  list(GET suite_cost 1 cost)
  add_test(NAME validation.${suite}
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR} /usr/bin/python3 -m validation.validate ${suite}
            --sinterbed $<TARGET_FILE:sinterbed> --out ${CMAKE_CURRENT_BINARY_DIR}/${suite} --threads 1)
  set_tests_properties(validation.${suite} PROPERTIES LABELS "validation" TIMEOUT 5400 COST ${cost})
endforeach()

# The search of `sinterbed calibrate` against an analytic law (a stand-in simulator; seconds).
add_test(NAME validation.calibrate_search
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_calibrate_search.py)
set_tests_properties(validation.calibrate_search PROPERTIES LABELS "app" TIMEOUT 120)

# calibrate and predict against a stand-in with a closed-form law: another recipe's runs in the
# output folder are run again, the reference blend is recognised, the sd's mean and 95 % interval;
# and the set point of an exact Ergun bed from predict's curve and from one run (seconds).
foreach(t calibrate_predict set_point_gas)
  add_test(NAME validation.${t}
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_${t}.py)
  set_tests_properties(validation.${t} PROPERTIES LABELS "app" TIMEOUT 120)
endforeach()

# The statistics behind the E sweep's granule-count check (validation/trend_stats.py) against
# numpy's least squares, the t density and series built with a known fall and scatter (seconds).
add_test(NAME validation.trend_stats
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_trend_stats.py)
set_tests_properties(validation.trend_stats PROPERTIES LABELS "app" TIMEOUT 120)

# The full suite's recorded results: reused by a later --full call, never by the reduced suite
# (validation/runner.py, record_full_runs.py; a stand-in simulator; seconds).
add_test(NAME validation.recorded_runs
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_recorded_runs.py)
set_tests_properties(validation.recorded_runs PROPERTIES LABELS "app" TIMEOUT 120)

# Every recorded bead bed is still the bed the suite would pour: its stored inputs digest equals
# that of the recipe validation/bead_recipe.py writes for its name now (seconds).
add_test(NAME validation.recorded_bead_recipes
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_recorded_bead_recipes.py)
set_tests_properties(validation.recorded_bead_recipes PROPERTIES LABELS "app" TIMEOUT 120)

# An unknown --pour is refused by both front ends, naming the option, the value and the allowed ones.
add_test(NAME validation.bad_pour_cli
  COMMAND $<TARGET_FILE:sinterbed> validate glass-beads --pour rough)
set_tests_properties(validation.bad_pour_cli PROPERTIES LABELS "app" TIMEOUT 60
  PASS_REGULAR_EXPRESSION "--pour: rough not in \\{peer,gentle\\}")
add_test(NAME validation.bad_pour_script
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR} /usr/bin/python3 -m validation.validate glass-beads --pour rough
          --sinterbed $<TARGET_FILE:sinterbed> --out ${CMAKE_CURRENT_BINARY_DIR}/bad_pour)
set_tests_properties(validation.bad_pour_script PROPERTIES LABELS "app" TIMEOUT 60
  PASS_REGULAR_EXPRESSION "argument --pour: invalid choice: 'rough' \\(choose from 'gentle', 'peer'\\)")

# `sinterbed calibrate`'s options out of range are refused before any run, naming the option, the
# value and the allowed range (a tolerance of 2 would accept any answer; a bed height of 0.5 mm is
# a unit mistake).
foreach(bad "tolerance;2;--tolerance: Value 2 not in range 0.0001"
            "max-evaluations;1;--max-evaluations: Value 1 not in range 2 to 100"
            "measured-bed-height-mm;0.5;--measured-bed-height-mm: Value 0.5 not in range 1.0+ to 10000")
  list(GET bad 0 opt)
  list(GET bad 1 value)
  list(GET bad 2 message)
  add_test(NAME validation.calibrate_bad_${opt}
    COMMAND $<TARGET_FILE:sinterbed> calibrate --target-dp-pa 900 --${opt} ${value} -o ${CMAKE_CURRENT_BINARY_DIR}/bad_cal)
  set_tests_properties(validation.calibrate_bad_${opt} PROPERTIES LABELS "app" TIMEOUT 60
    PASS_REGULAR_EXPRESSION "${message}")
endforeach()

# validate.py's --seeds and --threads out of range are refused before any run (a negative seed
# count divided by zero in the report before).
foreach(bad "seeds;-1;--seeds: -1 not in 1-100" "threads;0;--threads: 0 not in 1-1024")
  list(GET bad 0 opt)
  list(GET bad 1 value)
  list(GET bad 2 message)
  add_test(NAME validation.bad_${opt}_script
    COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR} /usr/bin/python3 -m validation.validate glass-beads --${opt} ${value}
            --sinterbed $<TARGET_FILE:sinterbed> --out ${CMAKE_CURRENT_BINARY_DIR}/bad_${opt})
  set_tests_properties(validation.bad_${opt}_script PROPERTIES LABELS "app" TIMEOUT 60
    PASS_REGULAR_EXPRESSION "${message}")
endforeach()

# The set-point velocity of a bead bed read off its flow cases (Forchheimer fit) against a closed form.
add_test(NAME validation.set_point_velocity
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_set_point_velocity.py)
set_tests_properties(validation.set_point_velocity PROPERTIES LABELS "app" TIMEOUT 60)

# The porosity Ergun needs for a measured pressure drop, the flask porosity carried to the pot, and the
# window of porosity changes that would bring every bed within 10 % (forward Ergun as the judge).
add_test(NAME validation.porosity_window
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_porosity_window.py)
set_tests_properties(validation.porosity_window PROPERTIES LABELS "app" TIMEOUT 60)

# A suite stopped by a failed run still writes its report so far and says where it stopped
# (a simulator that always fails; seconds).
add_test(NAME validation.stopped_report
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_stopped_report.py)
set_tests_properties(validation.stopped_report PROPERTIES LABELS "app" TIMEOUT 120)

# validation/parts.json is the one list of the suite's parts: it holds every part the suite's code
# asks for, validate.py and `sinterbed validate` allow the same names (seconds).
add_test(NAME validation.parts_list
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_parts_list.py)
set_tests_properties(validation.parts_list PROPERTIES LABELS "app" TIMEOUT 120
  ENVIRONMENT "SINTERBED=$<TARGET_FILE:sinterbed>")

# The report of a run folder (validation/plots/run_report.py) on folders written with h5py: the
# set-point JPU over 535 mm against the Ergun-split quadratic solved here, bed mass and bulk
# density, the material as packed, the spread over seeds against numpy, and damaged folders
# (one line naming the file, exit 2, no traceback) (seconds).
add_test(NAME validation.run_report
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_run_report.py)
set_tests_properties(validation.run_report PROPERTIES LABELS "app" TIMEOUT 300)

# `sinterbed run` of a tiny base-blend recipe through its report: velocity and suction drives give
# the same set-point velocity, the suction and pack-recipe reports name what they ran, --seeds 2.
add_test(NAME validation.run_report_pipeline
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_run_report_pipeline.py)
set_tests_properties(validation.run_report_pipeline PROPERTIES LABELS "app" TIMEOUT 900
  ENVIRONMENT "SINTERBED=$<TARGET_FILE:sinterbed>;SINTERBED_WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/run_report_pipeline")

# validate.py and calibrate.py on damaged input: one line naming the file, exit 2, no traceback;
# validate.py still writes the report of what came before (stand-in simulator; seconds).
add_test(NAME validation.script_errors
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_script_errors.py)
set_tests_properties(validation.script_errors PROPERTIES LABELS "app" TIMEOUT 300)

# Wet packing, reduced (validation/wet_packing.py: `validate.py glass-beads --only wet`): 2 mm glass
# spheres poured dry and with 0.1, 1 and 3 % of their volume in water (capillary bridges), in a
# 24 mm column, against Feng and Yu's trend: looser when wet, then a plateau (about 2 min on one core).
add_test(NAME validation.wet_packing
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR} /usr/bin/python3 -m validation.validate glass-beads --only wet
          --sinterbed $<TARGET_FILE:sinterbed> --out ${CMAKE_CURRENT_BINARY_DIR}/wet_packing --threads 1)
set_tests_properties(validation.wet_packing PROPERTIES LABELS "validation" TIMEOUT 900 COST 150)

# The sensitivity study's synthetic blends keep their mass and move the Sauter mean and spread as named.
add_test(NAME validation.sensitivity_blends
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_sensitivity_blends.py)
set_tests_properties(validation.sensitivity_blends PROPERTIES LABELS "validation" TIMEOUT 60)

# The Python side's bed reader: the packer's schema only, the report's attributes named (seconds).
add_test(NAME validation.bed_file
  COMMAND ${CMAKE_COMMAND} -E env PYTHONPATH=${PROJECT_SOURCE_DIR}
          /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_bed_file.py)
set_tests_properties(validation.bed_file PROPERTIES LABELS "app" TIMEOUT 120)
