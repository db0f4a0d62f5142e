# sinterbed_dem: the discrete-element engine (pour and settle the bed).
add_library(sinterbed_dem
  src/particles.cpp
  src/system.cpp
  src/system_step.cpp
  src/system_neighbors.cpp
  src/system_forces.cpp
  src/system_fused_hertz.cpp
  src/system_fused_family.cpp
  src/embedding.cpp
  src/size_sampler.cpp
  src/time_step.cpp
  src/pour/pour_settle.cpp
  src/contact/contact_batch.cpp
  src/contact/law_params.cpp
  src/contact/interaction.cpp
  src/contact/builtin_laws.cpp
  src/contact/hertz_mindlin.cpp
  src/contact/linear_spring_dashpot.cpp
  src/contact/linear_hysteretic.cpp
  src/contact/tangential_history.cpp
  src/contact/rolling_constant_torque.cpp
  src/contact/rolling_epsd.cpp
  src/contact/adhesion_force_fraction.cpp
  src/contact/adhesion_linear_cohesion.cpp
  src/contact/adhesion_jkr_simplified.cpp
  src/contact/adhesion_capillary_soulie.cpp
  src/shape/sphere_shape.cpp
  src/shape/convex_core.cpp
  src/shape/shape_spec.cpp
  src/shape/rounded_mass_properties.cpp
  src/shape/rounded_solid.cpp
  src/shape/rounded_shapes.cpp
  src/shape/mesh_body_contact.cpp
  src/shape/body_samples.cpp
  src/shape/shape_statistics.cpp
  src/shape/surface_mesh.cpp
  src/wall/walls.cpp
  src/neighbor/neighbor_list.cpp
  src/neighbor/hierarchical_grid.cpp
  src/bed_analysis.cpp
  src/moving_particles.cpp
  src/io/hdf5_file.cpp
  src/io/hdf5_data.cpp
  src/io/bed_file.cpp
  src/io/checkpoint_file.cpp
  src/io/bed_xdmf.cpp
  src/io/vtp_writer.cpp
  src/io/pour_snapshots.cpp
  src/recipe/recipe.cpp
  src/recipe/recipe_materials.cpp
  src/recipe/recipe_pot_particles.cpp
  src/recipe/recipe_walls.cpp
  src/recipe/recipe_interactions.cpp
  src/recipe/recipe_pour.cpp
  src/recipe/recipe_run_controls.cpp
  src/lammps/lammps_mapping.cpp
  src/lammps/lammps_deck.cpp
  src/lammps/lammps_dump.cpp
)
target_include_directories(sinterbed_dem PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
# Mesh walls and granule hulls use CGAL (header-only: the AABB tree, the STL reader,
# quickhull on exact predicates). CGAL's target adds -frounding-math, which would
# slow the force loop, so only these files are compiled with it, as an object
# library of their own.
find_package(CGAL REQUIRED)
add_library(sinterbed_dem_mesh OBJECT src/wall/mesh_wall.cpp src/shape/convex_hull.cpp)
set_target_properties(sinterbed_dem_mesh PROPERTIES POSITION_INDEPENDENT_CODE ON)
target_include_directories(sinterbed_dem_mesh PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(sinterbed_dem_mesh PRIVATE CGAL::CGAL Eigen3::Eigen fmt::fmt)
target_sources(sinterbed_dem PRIVATE $<TARGET_OBJECTS:sinterbed_dem_mesh>)
# the hull's exact predicates fall back to GMP and MPFR: their libraries, not CGAL's flags
target_link_libraries(sinterbed_dem PRIVATE $<LINK_ONLY:CGAL::CGAL>)
# sinterbed_config: the pack recipe's tables are field tables, and its reference (recipe.hpp)
# is made of their field docs. sinterbed_granulation: the size laws the pour samples with.
target_link_libraries(sinterbed_dem PUBLIC Eigen3::Eigen OpenMP::OpenMP_CXX fmt::fmt sinterbed_config
                      PRIVATE PkgConfig::TOMLPP ${HDF5_C_LIBRARIES} sinterbed_granulation)
target_include_directories(sinterbed_dem PRIVATE ${HDF5_C_INCLUDE_DIRS})
target_compile_definitions(sinterbed_dem PRIVATE SINTERBED_DEM_VERSION="${PROJECT_VERSION}")
# The commit the engine is built from, stored in every bed file beside the version. Taken at
# configure time; CMake configures again whenever HEAD moves (a commit or a checkout appends to
# logs/HEAD), so the stored commit is not an older one. Only bed_file.cpp sees it, so a new
# commit recompiles that one file. "unknown" outside a git checkout (a source tarball).
execute_process(COMMAND git rev-parse --short HEAD WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                OUTPUT_VARIABLE SINTERBED_GIT_COMMIT OUTPUT_STRIP_TRAILING_WHITESPACE
                RESULT_VARIABLE sinterbed_git_rc ERROR_QUIET)
if(NOT sinterbed_git_rc EQUAL 0 OR SINTERBED_GIT_COMMIT STREQUAL "")
  set(SINTERBED_GIT_COMMIT "unknown")
else()
  foreach(ref HEAD logs/HEAD)
    execute_process(COMMAND git rev-parse --git-path ${ref} WORKING_DIRECTORY "${PROJECT_SOURCE_DIR}"
                    OUTPUT_VARIABLE sinterbed_git_file OUTPUT_STRIP_TRAILING_WHITESPACE ERROR_QUIET)
    get_filename_component(sinterbed_git_file "${sinterbed_git_file}" ABSOLUTE BASE_DIR "${PROJECT_SOURCE_DIR}")
    if(EXISTS "${sinterbed_git_file}")
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${sinterbed_git_file}")
    endif()
  endforeach()
endif()
set_source_files_properties(src/io/bed_file.cpp PROPERTIES
                            COMPILE_DEFINITIONS "SINTERBED_GIT_COMMIT=\"${SINTERBED_GIT_COMMIT}\"")
# sqrt without the errno branch: same results (sqrtsd), fewer instructions in the force loop.
target_compile_options(sinterbed_dem PRIVATE -fno-math-errno)
# The force loop is the hot path and the engine is built on the machine that runs it, so by
# default it uses that machine's vector unit and fused multiply-adds (as GROMACS picks its SIMD
# level at configure time): 7-10 % off the 24,500-bead peer pour on the AVX-512 test host
# (dem/README.md "Fused force loop"). Results then differ from a portable build's at rounding
# level. -DSINTERBED_DEM_NATIVE=OFF builds a binary that runs on any x86-64.
include(CheckCXXCompilerFlag)
check_cxx_compiler_flag(-march=native SINTERBED_HAVE_MARCH_NATIVE)
option(SINTERBED_DEM_NATIVE "Compile the DEM engine with -march=native" ${SINTERBED_HAVE_MARCH_NATIVE})
# PUBLIC: every file that includes the engine's headers is compiled for the same vector unit.
# Eigen aligns its vectorisable types (a quaternion, a 4-vector) to that unit's width, so a
# caller built without it lays out a struct holding one differently from the engine: a
# shaped-granule test crashed on a Placement the two sides did not agree on.
if(SINTERBED_DEM_NATIVE)
  target_compile_options(sinterbed_dem PUBLIC -march=native)
endif()
