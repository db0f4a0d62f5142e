# openfoam_case: the pot-grate case generator (plain C++, no OpenFOAM link).
add_library(sinterbed_case
  src/foam_file.cpp
  src/block_mesh_dict.cpp
  src/case_dictionaries.cpp
  src/case_fields.cpp
  src/case_recipe.cpp
  src/validate.cpp
  src/case_folder.cpp)
target_include_directories(sinterbed_case PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}/include")
# sinterbed_config: the case recipe's tables (case_fields.hpp) are field tables, and values from
# the recipe are shown escaped and cut.
target_link_libraries(sinterbed_case PUBLIC fmt::fmt sinterbed_config PRIVATE PkgConfig::TOMLPP)
