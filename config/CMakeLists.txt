# sinterbed_config: how every recipe kind declares its tables (config/field_table.hpp: key, unit,
# range, default and meaning of each field, once), the one error format for input files, and
# the reference generated from the declarations.
add_library(sinterbed_config
  src/field_text.cpp
  src/message_text.cpp
)
add_library(sinterbed::config ALIAS sinterbed_config)
target_include_directories(sinterbed_config PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_compile_features(sinterbed_config PUBLIC cxx_std_17)
# field_table.hpp reads toml++ tables, so its users compile against toml++ too.
target_link_libraries(sinterbed_config PUBLIC fmt::fmt PkgConfig::TOMLPP)
target_compile_options(sinterbed_config PRIVATE -Wall -Wextra -Wpedantic)
