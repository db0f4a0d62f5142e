# Unit and small integration tests of the DEM engine (sinterbed_dem).
add_executable(sinterbed_dem_tests
  test_collision.cpp
  test_hysteretic_law.cpp
  test_friction_rolling.cpp
  test_energy.cpp
  test_adhesion.cpp
  test_liquid.cpp
  test_restart_determinism.cpp
  test_recipe_validation.cpp
  test_fused_kernel.cpp
  test_convex_core.cpp
  test_rounded_solid.cpp
  test_body_samples.cpp
  test_shape_statistics.cpp
  test_surface_mesh.cpp
  test_shaped_bodies.cpp
  test_shaped_mesh_wall.cpp
  test_rigid_rotation.cpp
  test_history_rotation.cpp
  test_packing.cpp
  test_bed_analysis.cpp
  test_moving_particles.cpp
  test_size_sampler.cpp
  test_neighbor_search.cpp
  test_embedding.cpp
  test_mesh_wall.cpp
  test_deferred_kick.cpp
  test_progress_estimate.cpp
  test_vtp_writer.cpp
  test_pour_snapshots.cpp
  test_bed_file.cpp
  test_lammps_engine.cpp
)
target_link_libraries(sinterbed_dem_tests PRIVATE sinterbed_dem PkgConfig::TOMLPP GTest::gtest_main)
target_include_directories(sinterbed_dem_tests PRIVATE ${CMAKE_CURRENT_SOURCE_DIR} ${HDF5_C_INCLUDE_DIRS})
gtest_discover_tests(sinterbed_dem_tests PROPERTIES LABELS dem ENVIRONMENT OMP_NUM_THREADS=2)
