#include "sinterbed/granulation/blend_file.hpp"

#include "sinterbed/granulation/input_error.hpp"
#include <fmt/format.h>

#include "file_fields_detail.hpp"
#include "sinterbed/config/message_text.hpp"
#include "toml_text.hpp"

namespace sinterbed::granulation {

SieveTable parseBlendToml(std::string_view toml_text, const std::string& source) {
  const toml::table root = detail::parseToml(toml_text, source);
  for (const auto& [key, node] : root)
    if (key.str() != "blend")
      throw InputError(fmt::format("{}: unknown table [{}]: allowed [blend]", source,
                                   config::messageText(key.str())));
  const toml::node* blend = root.get("blend");
  if (blend == nullptr || !blend->is_table())
    throw InputError(fmt::format("{}: [blend] {}: allowed a table [blend]", source,
                                 blend == nullptr ? "is missing" : "is not a table"));
  SieveTable table;
  try {
    detail::blendTable().read(blend->as_table(), table, source);
  } catch (const config::ConfigError& e) {
    throw InputError(e.what());
  }
  try {
    validateSieveTable(table);
  } catch (const InputError& error) {
    throw InputError(source + ": " + error.what());
  }
  return table;
}

SieveTable loadBlendFile(const std::filesystem::path& path) {
  return parseBlendToml(detail::readTextFile(path.string()), path.string());
}

SieveTable loadBlendByName(std::string_view name, const std::filesystem::path& dir) {
  return loadBlendFile(findNamedFile(dir, name, "blend"));
}

}  // namespace sinterbed::granulation
