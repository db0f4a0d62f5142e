add_executable(sinterbed_case_tests test_case_generator.cpp test_case_fields.cpp)
target_link_libraries(sinterbed_case_tests PRIVATE sinterbed_case GTest::gtest_main)
gtest_discover_tests(sinterbed_case_tests TEST_PREFIX "case." DISCOVERY_TIMEOUT 60)

# Integration checks of packedBedFoam on generated pot-grate cases against analytic
# expectations (Ergun, its inverse, the annuli integral, the ideal gas), each a CTest
# test labelled "openfoam".
if(SINTERBED_WITH_OPENFOAM)
  find_program(PYTHON3_WITH_NUMPY /usr/bin/python3 REQUIRED)
  foreach(check ergun_sweep end_cells suction radial_profile mesh_independence parallel transient gas_density bad_input
                generator_limits rerun relocate allclean postprocess superficial_flux
                superficial_inlet summary_json)
    add_test(NAME openfoam.${check}
      COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/potgrate_checks.py ${check}
              --sinterbed $<TARGET_FILE:sinterbed>
              --workdir ${CMAKE_CURRENT_BINARY_DIR}/cases_${check})
    set_tests_properties(openfoam.${check} PROPERTIES LABELS "openfoam" TIMEOUT 1800)
  endforeach()
  # The longest solver check (seconds on a 2 GHz Zen 1 core): `ctest -j` starts it early.
  set_tests_properties(openfoam.mesh_independence PROPERTIES COST 450)
endif()

# sinterbed case --bed-file: the case's pot is the bed's, bed options are refused, a particle as wide
# as the pot is refused (no OpenFOAM run).
add_test(NAME case.bed_file_pot
  COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_bed_pot.py)
set_tests_properties(case.bed_file_pot PROPERTIES LABELS "app" TIMEOUT 120
  ENVIRONMENT "SINTERBED=$<TARGET_FILE:sinterbed>;WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/bed_pot_checks")
