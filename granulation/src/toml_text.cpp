#include "toml_text.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "sinterbed/granulation/input_error.hpp"
#include "sinterbed/config/message_text.hpp"

namespace sinterbed::granulation::detail {

using config::messageText;

toml::table parseToml(std::string_view text, const std::string& source) {
  try {
    return toml::parse(text, source);
  } catch (const toml::parse_error& error) {
    const auto& begin = error.source().begin;
    throw InputError(fmt::format("{}:{}:{}: not valid TOML: {}", source, begin.line,
                                 begin.column, error.description()));
  }
}

std::string readTextFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(fmt::format("cannot open '{}'", messageText(path)));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace sinterbed::granulation::detail
