# sinterbed_granulation: size distributions from sieve tables, sampling of particle diameters for
# the packer, granule material sets and their coarse graining. See README.md.

add_library(sinterbed_granulation
  src/adhesion_law.cpp
  src/blend_file.cpp
  src/class_mean.cpp
  src/coarse_graining.cpp
  src/data_dir.cpp
  src/diameter_sampler.cpp
  src/file_fields.cpp
  src/log_uniform_law.cpp
  src/material_file.cpp
  src/number_fractions.cpp
  src/number_log_uniform_law.cpp
  src/rosin_rammler_law.cpp
  src/sauter_mean.cpp
  src/sieve_table.cpp
  src/size_distribution.cpp
  src/size_law_selection.cpp
  src/toml_text.cpp
  src/truncation.cpp
)
add_library(sinterbed::granulation ALIAS sinterbed_granulation)

target_include_directories(sinterbed_granulation
  PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_compile_features(sinterbed_granulation PUBLIC cxx_std_17)
# toml++ stays an implementation detail: no public header includes it.
target_link_libraries(sinterbed_granulation PUBLIC fmt::fmt sinterbed_config PRIVATE PkgConfig::TOMLPP)
target_compile_options(sinterbed_granulation PRIVATE -Wall -Wextra -Wpedantic)

# The shipped materials/ and blends/ are read from the source tree (granulationDataDir();
# $SINTERBED_DATA_DIR overrides it at run time).
target_compile_definitions(sinterbed_granulation
  PRIVATE SINTERBED_GRANULATION_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
