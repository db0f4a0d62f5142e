add_executable(sinterbed_case_tests test_case_generator.cpp test_case_fields.cpp)
target_link_libraries(sinterbed_case_tests PRIVATE sinterbed_case GTest::gtest_main)
gtest_discover_tests(sinterbed_case_tests TEST_PREFIX "case." DISCOVERY_TIMEOUT 60)

# Integration checks of packedBedFoam on generated pot-grate cases against analytic
# expectations (Ergun, its inverse, the annuli integral, the ideal gas), each a CTest
# test labelled "openfoam".
if(SINTERBED_WITH_OPENFOAM)
  find_program(PYTHON3_WITH_NUMPY /usr/bin/python3 REQUIRED)
  # check:class of tests/openfoam_case/test_potgrate.py
  foreach(pair ergun_sweep:TestErgunSweep end_cells:TestEndCells suction:TestSuction
               radial_profile:TestRadialProfile mesh_independence:TestMeshIndependence parallel:TestParallel
               transient:TestTransient gas_density:TestGasDensity bad_input:TestBadInput
               generator_limits:TestGeneratorLimits rerun:TestRerun relocate:TestRelocate allclean:TestAllclean
               postprocess:TestPostprocess superficial_flux:TestSuperficialFlux
               superficial_inlet:TestSuperficialInlet summary_json:TestSummaryJson)
    string(REPLACE ":" ";" pair ${pair})
    list(GET pair 0 check)
    list(GET pair 1 class)
    add_test(NAME openfoam.${check}
      COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_potgrate.py::${class})
    set_tests_properties(openfoam.${check} PROPERTIES LABELS "openfoam" TIMEOUT 1800
      ENVIRONMENT "SINTERBED=$<TARGET_FILE:sinterbed>;WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/cases_${check}")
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
