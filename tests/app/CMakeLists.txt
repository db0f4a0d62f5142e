# The `sinterbed` program's own input checks (run recipes).
add_test(NAME app.run_recipe_bad_input
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/run_recipe_checks.py
          --sinterbed $<TARGET_FILE:sinterbed> --workdir ${CMAKE_CURRENT_BINARY_DIR}/run_recipe_checks)
set_tests_properties(app.run_recipe_bad_input PROPERTIES LABELS "app" TIMEOUT 600)

# A pack killed by SIGTERM resumes from its checkpoint to the bit-identical bed.
add_test(NAME app.pack_interrupt_resume
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/pack_interrupt_checks.py
          --sinterbed $<TARGET_FILE:sinterbed>
          --recipe-maker ${PROJECT_SOURCE_DIR}/benchmarks/dem/make_pour_recipe.py
          --workdir ${CMAKE_CURRENT_BINARY_DIR}/pack_interrupt_checks)
set_tests_properties(app.pack_interrupt_resume PROPERTIES LABELS "app;dem" TIMEOUT 900)

# `sinterbed analyse` on a hand-built lattice bed: porosities against geometry, --update, bad input.
add_test(NAME app.analyse_bed
  COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/analyse_checks.py
          --sinterbed $<TARGET_FILE:sinterbed> --workdir ${CMAKE_CURRENT_BINARY_DIR}/analyse_checks)
set_tests_properties(app.analyse_bed PROPERTIES LABELS "app;dem" TIMEOUT 300)
