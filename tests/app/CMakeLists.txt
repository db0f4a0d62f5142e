# The `sinterbed` program's own input checks (run recipes).
add_test(NAME app.run_recipe_bad_input
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_run_recipe_bad_input.py)
set_tests_properties(app.run_recipe_bad_input PROPERTIES LABELS "app" TIMEOUT 600
  ENVIRONMENT "SINTERBED=$<TARGET_FILE:sinterbed>;WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/run_recipe_checks")

# A pack killed by SIGTERM resumes from its checkpoint to the bit-identical bed.
add_test(NAME app.pack_interrupt_resume
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_pack_interrupt_resume.py)
set_tests_properties(app.pack_interrupt_resume PROPERTIES LABELS "app;dem" TIMEOUT 900
  ENVIRONMENT "SINTERBED=$<TARGET_FILE:sinterbed>;WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/pack_interrupt_checks;SINTERBED_SOURCE=${PROJECT_SOURCE_DIR}")

# `sinterbed analyse` on a hand-built lattice bed: porosities against geometry, --update, bad input.
add_test(NAME app.analyse_bed
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_analyse_bed.py)
set_tests_properties(app.analyse_bed PROPERTIES LABELS "app;dem" TIMEOUT 300
  ENVIRONMENT "SINTERBED=$<TARGET_FILE:sinterbed>;WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/analyse_checks")

# A write that fails (file-size limit, full tmpfs) exits 1 naming the file and the reason; earlier files stay.
add_test(NAME app.bed_write_failure
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_bed_write_failure.py)
set_tests_properties(app.bed_write_failure PROPERTIES LABELS "app;dem" TIMEOUT 300
  ENVIRONMENT "SINTERBED=$<TARGET_FILE:sinterbed>;WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/bed_write_failure_checks;SINTERBED_SOURCE=${PROJECT_SOURCE_DIR}")

# Output folders whose names hold quotes and command substitutions are only paths.
add_test(NAME app.child_process_argv
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_child_process_argv.py)
set_tests_properties(app.child_process_argv PROPERTIES LABELS "app" TIMEOUT 600
  ENVIRONMENT "SINTERBED=$<TARGET_FILE:sinterbed>;WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/child_process_checks")

# Recipe text longer than an HDF5 attribute holds (a long comment, material name, 2,000 sieve classes) is stored whole.
add_test(NAME app.pack_long_recipe
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_pack_long_recipe.py)
set_tests_properties(app.pack_long_recipe PROPERTIES LABELS "app;dem" TIMEOUT 300
  ENVIRONMENT "SINTERBED=$<TARGET_FILE:sinterbed>;WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/long_text_checks;SINTERBED_SOURCE=${PROJECT_SOURCE_DIR}")

# One strict bed reader: analyse and flow --bed-file refuse impossible beds (schema, NaN, outside the pot, ...).
add_test(NAME app.bed_schema_strict
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_bed_schema_strict.py)
set_tests_properties(app.bed_schema_strict PROPERTIES LABELS "app;dem" TIMEOUT 300
  ENVIRONMENT "SINTERBED=$<TARGET_FILE:sinterbed>;WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/bed_schema_checks;SINTERBED_SOURCE=${PROJECT_SOURCE_DIR}")

# `cmake --install` gives a tree that runs a whole run and its report on its own.
add_test(NAME app.install_tree
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_install_tree.py)
set_tests_properties(app.install_tree PROPERTIES LABELS "app" TIMEOUT 600
  ENVIRONMENT "CMAKE=${CMAKE_COMMAND};SINTERBED_BUILD=${PROJECT_BINARY_DIR};SINTERBED_SOURCE=${PROJECT_SOURCE_DIR};WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/install_checks")

# bed.h5 describes itself (units, UTF-8 strings, labelled profile columns, code commit) and bed.xmf opens it in ParaView.
add_test(NAME app.bed_self_describing
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_bed_self_describing.py)
set_tests_properties(app.bed_self_describing PROPERTIES LABELS "app;dem" TIMEOUT 600
  ENVIRONMENT "SINTERBED=$<TARGET_FILE:sinterbed>;WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/bed_self_describing_checks;SINTERBED_SOURCE=${PROJECT_SOURCE_DIR}")

# `run --seeds N`: N packings of one recipe and their spread in the report.
add_test(NAME app.run_seeds
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_run_seeds.py)
set_tests_properties(app.run_seeds PROPERTIES LABELS "app" TIMEOUT 900
  ENVIRONMENT "SINTERBED=$<TARGET_FILE:sinterbed>;WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/run_seeds_checks")

# `validate --only` takes its parts from validation/parts.json, the suite's own list.
add_test(NAME app.validate_parts
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_validate_parts.py)
set_tests_properties(app.validate_parts PROPERTIES LABELS "app" TIMEOUT 120
  ENVIRONMENT "SINTERBED=$<TARGET_FILE:sinterbed>;WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/validate_parts_checks;SINTERBED_SOURCE=${PROJECT_SOURCE_DIR}")

# `sinterbed calibrate` (sphericity) then `sinterbed predict` on a tiny column: the reference blend back
# at its measured JPU, a coarser blend more permeable, bad calibrations and blends refused before packing.
add_test(NAME app.predict
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_predict.py)
set_tests_properties(app.predict PROPERTIES LABELS "app" TIMEOUT 900
  ENVIRONMENT "SINTERBED=$<TARGET_FILE:sinterbed>;WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/predict_checks;SINTERBED_SOURCE=${PROJECT_SOURCE_DIR}")

# A run recipe's adhesion: a material's moisture as capillary bridges (granule-granule and
# granule-wall), the force fraction kept available, mismatches refused (app/run_recipe.cpp and the
# two files it hands on to, compiled in here; the pack recipe it writes is read back by the DEM's
# parser; milliseconds); a cut inside a sieve class split by the law the DEM samples it with.
add_executable(sinterbed_run_recipe_tests test_run_recipe_moisture.cpp test_run_recipe_shape.cpp test_prepare_granules.cpp
  ${PROJECT_SOURCE_DIR}/app/run_recipe.cpp
  ${PROJECT_SOURCE_DIR}/app/run_recipe_fields.cpp
  ${PROJECT_SOURCE_DIR}/app/prepare_granules.cpp ${PROJECT_SOURCE_DIR}/app/pack_recipe_writer.cpp)
target_include_directories(sinterbed_run_recipe_tests PRIVATE ${PROJECT_SOURCE_DIR}/app)
target_link_libraries(sinterbed_run_recipe_tests
  PRIVATE sinterbed_granulation sinterbed_dem fmt::fmt PkgConfig::TOMLPP GTest::gtest_main)
gtest_discover_tests(sinterbed_run_recipe_tests TEST_PREFIX "app." PROPERTIES LABELS app)

# The generated recipe reference is current, and every field in it is documented.
add_test(NAME app.recipe_reference
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_recipe_reference.py)
set_tests_properties(app.recipe_reference PROPERTIES LABELS "app" TIMEOUT 60
  ENVIRONMENT "SINTERBED=$<TARGET_FILE:sinterbed>;SINTERBED_SOURCE=${PROJECT_SOURCE_DIR}")

# `sinterbed run` with two-way coupling at the suction: a soft tiny bed shrinks, densifies and passes
# less air; an exchange limit is reported as not at rest; bad two-way keys are refused before packing.
add_test(NAME app.two_way_run
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_two_way_run.py)
set_tests_properties(app.two_way_run PROPERTIES LABELS "app;coupling" TIMEOUT 600
  ENVIRONMENT "SINTERBED=$<TARGET_FILE:sinterbed>;WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/two_way_run_checks;SINTERBED_SOURCE=${PROJECT_SOURCE_DIR}")

# The LAMMPS pack engine: the bead pour on 1 and 2 ranks against this engine, the deck rerun by hand, refusals.
add_test(NAME app.lammps_engine
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_lammps_engine.py)
set_tests_properties(app.lammps_engine PROPERTIES LABELS "app;dem" TIMEOUT 600
  ENVIRONMENT "SINTERBED=$<TARGET_FILE:sinterbed>;WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/lammps_engine_checks")
