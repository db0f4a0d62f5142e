#pragma once
// Internal: a blend or material file's text and its TOML; the fields themselves are read by
// their tables (file_fields.cpp).

#include <toml++/toml.h>

#include <string>
#include <string_view>

namespace sinterbed::granulation::detail {

// Parses TOML text; a syntax error becomes InputError "<source>:<line>:<column>: <reason>".
toml::table parseToml(std::string_view text, const std::string& source);
// Reads a whole file; throws InputError when it cannot be opened.
std::string readTextFile(const std::string& path);

}  // namespace sinterbed::granulation::detail
