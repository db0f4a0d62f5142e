add_executable(sinterbed_cfd_tests test_gidaspow_drag.cpp test_air_properties.cpp
  test_ergun_drag.cpp test_bvk_drag.cpp test_eisfeld_schnitzlein_drag.cpp test_particle_samples.cpp)
target_link_libraries(sinterbed_cfd_tests PRIVATE sinterbed_cfd_core sinterbed_particle_bed sinterbed_dem GTest::gtest_main)
gtest_discover_tests(sinterbed_cfd_tests TEST_PREFIX "cfd." DISCOVERY_TIMEOUT 60)

# DEM -> CFD coupling checks: a poured DEM bed mapped into the pot case and run, against
# Ergun, conservation and the force balance; each a CTest test labelled "coupling".
if(SINTERBED_WITH_OPENFOAM)
  # check:class of tests/cfd_coupling/test_coupling.py
  foreach(pair ergun_velocities:TestErgunVelocities conservation:TestConservation force_balance:TestForceBalance
               mesh_cells:TestMeshCells parallel:TestParallel two_way:TestTwoWay bad_input:TestBadInput
               wall_fines:TestWallFines postprocess:TestPostprocess relocate:TestRelocate drag_vtp:TestDragVtp
               superficial_inlet:TestSuperficialInlet json_reports:TestJsonReports shaped_bed:TestShapedBed)
    string(REPLACE ":" ";" pair ${pair})
    list(GET pair 0 check)
    list(GET pair 1 class)
    add_test(NAME coupling.${check}
      COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_coupling.py::${class})
    set_tests_properties(coupling.${check} PROPERTIES LABELS "coupling" TIMEOUT 1800
      ENVIRONMENT "SINTERBED=$<TARGET_FILE:sinterbed>;WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/coupling_${check};SINTERBED_SOURCE=${PROJECT_SOURCE_DIR}")
  endforeach()
  # The longest coupling check (seconds on a 2 GHz Zen 1 core): `ctest -j` starts it early.
  set_tests_properties(coupling.two_way PROPERTIES COST 110)
  # The mapped bed against bed.h5 alone: the DEM's solid in the bed for every smoothing width, a
  # drop that barely depends on it, a two-shape bed's cell sphericity in closed form.
  add_test(NAME coupling.bed_mapping
    COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider ${CMAKE_CURRENT_SOURCE_DIR}/test_bed_mapping.py)
  set_tests_properties(coupling.bed_mapping PROPERTIES LABELS "coupling" TIMEOUT 1800
    ENVIRONMENT "SINTERBED=$<TARGET_FILE:sinterbed>;WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/bed_mapping_checks;SINTERBED_SOURCE=${PROJECT_SOURCE_DIR}")
endif()

# Dense-bed drag laws in tiny uniform pot cases, each a CTest test labelled "drag"
# (and "openfoam": they run packedBedFoam).
if(SINTERBED_WITH_OPENFOAM)
  # check:class of tests/cfd_coupling/test_drag_closures.py
  foreach(pair laws:TestLaws bad_input:TestBadInput generator:TestGenerator)
    string(REPLACE ":" ";" pair ${pair})
    list(GET pair 0 check)
    list(GET pair 1 class)
    add_test(NAME drag.${check}
      COMMAND /usr/bin/python3 -m pytest -q -p no:cacheprovider
              ${CMAKE_CURRENT_SOURCE_DIR}/test_drag_closures.py::${class})
    set_tests_properties(drag.${check} PROPERTIES LABELS "drag;openfoam" TIMEOUT 600
      ENVIRONMENT "SINTERBED=$<TARGET_FILE:sinterbed>;WORKDIR=${CMAKE_CURRENT_BINARY_DIR}/drag_${check}")
  endforeach()
endif()
