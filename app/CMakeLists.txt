# The `sinterbed` command-line program. Each subcommand lives in its own
# command_<name>.cpp and is compiled in when it exists.
add_executable(sinterbed main.cpp)
target_link_libraries(sinterbed PRIVATE CLI11::CLI11 fmt::fmt nlohmann_json::nlohmann_json)
foreach(cmd granulate pack analyse case flow run report validate calibrate predict reference)
  if(EXISTS "${CMAKE_CURRENT_SOURCE_DIR}/command_${cmd}.cpp")
    target_sources(sinterbed PRIVATE command_${cmd}.cpp)
    string(TOUPPER ${cmd} CMD)
    target_compile_definitions(sinterbed PRIVATE SINTERBED_HAS_${CMD}_COMMAND=1)
  endif()
endforeach()
target_sources(sinterbed PRIVATE case_options.cpp run_recipe.cpp run_recipe_fields.cpp run_inputs.cpp app_paths.cpp child_process.cpp
  output_lock.cpp python_stage.cpp calibration_file.cpp lammps_pack.cpp pack_summary.cpp
  prepare_granules.cpp pack_recipe_writer.cpp)
target_link_libraries(sinterbed PRIVATE PkgConfig::TOMLPP)
foreach(lib sinterbed_config sinterbed_granulation sinterbed_dem sinterbed_case sinterbed_particle_bed)
  if(TARGET ${lib})
    target_link_libraries(sinterbed PRIVATE ${lib})
  endif()
endforeach()
target_compile_definitions(sinterbed PRIVATE
  SINTERBED_VERSION="${PROJECT_VERSION}"
  SINTERBED_BINARY_DIR="${PROJECT_BINARY_DIR}"
  SINTERBED_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
