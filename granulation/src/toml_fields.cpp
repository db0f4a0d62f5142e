#include "toml_fields.hpp"

#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

#include "sinterbed/granulation/input_error.hpp"
#include "sinterbed/config/message_text.hpp"

namespace sinterbed::granulation::detail {

using config::messageText;
namespace {

std::string quote(const toml::node& node) {
  std::ostringstream text;
  if (node.is_string()) {
    text << '"' << messageText(node.as_string()->get()) << '"';
  } else if (node.is_table()) {
    text << "a table";
  } else if (node.is_array()) {
    text << "an array";
  } else if (const auto* f = node.as_floating_point()) {
    text << fmt::format("{}", f->get());  // shortest round-trip: 0.1, not 0.10000000000000001
  } else if (const auto* i = node.as_integer()) {
    text << i->get();
  } else {
    node.visit([&](const auto& value) { text << value; });
  }
  return text.str();
}

}  // namespace

bool Allowed::contains(double x) const {
  if (!std::isfinite(x)) return false;
  const bool above = min_inclusive ? x >= min : x > min;
  const bool below = max_inclusive ? x <= max : x < max;
  return above && below;
}

std::string Allowed::describe() const {
  const std::string upper = std::isinf(max) ? std::string("inf") : fmt::format("{:g}", max);
  return fmt::format("a number in {}{:g}, {}{}{}{}", min_inclusive ? '[' : '(', min, upper,
                     max_inclusive && !std::isinf(max) ? ']' : ')', unit.empty() ? "" : " ",
                     unit);
}

FieldReader::FieldReader(const toml::table& table, std::string table_name, std::string source)
    : table_(table), table_name_(std::move(table_name)), source_(std::move(source)) {}

void FieldReader::refuse(std::string_view key, std::string_view value_text,
                         std::string_view allowed) const {
  const std::string field =
      table_name_.empty() ? std::string(key) : table_name_ + "." + std::string(key);
  throw InputError(fmt::format("{}: {} {}: allowed {}", source_, field, value_text, allowed));
}

double FieldReader::number(std::string_view key, const Allowed& allowed) const {
  const toml::node* node = table_.get(key);
  if (node == nullptr) refuse(key, "is missing", allowed.describe());
  double value = 0.0;
  if (const auto* f = node->as_floating_point()) {
    value = f->get();
  } else if (const auto* i = node->as_integer()) {
    value = static_cast<double>(i->get());
  } else {
    refuse(key, fmt::format("= {} is not a number", quote(*node)), allowed.describe());
  }
  if (!allowed.contains(value)) refuse(key, fmt::format("= {}", value), allowed.describe());
  return value;
}

std::vector<double> FieldReader::numbers(std::string_view key, const Allowed& allowed) const {
  const toml::node* node = table_.get(key);
  const std::string what = "an array of numbers, each " + allowed.describe();
  if (node == nullptr) refuse(key, "is missing", what);
  const toml::array* array = node->as_array();
  if (array == nullptr) refuse(key, fmt::format("= {} is not an array", quote(*node)), what);
  std::vector<double> values;
  for (std::size_t i = 0; i < array->size(); ++i) {
    const toml::node& element = *array->get(i);
    const std::string element_key = fmt::format("{}[{}]", key, i);
    double value = 0.0;
    if (const auto* f = element.as_floating_point()) {
      value = f->get();
    } else if (const auto* n = element.as_integer()) {
      value = static_cast<double>(n->get());
    } else {
      refuse(element_key, fmt::format("= {} is not a number", quote(element)), allowed.describe());
    }
    if (!allowed.contains(value)) {
      refuse(element_key, fmt::format("= {}", value), allowed.describe());
    }
    values.push_back(value);
  }
  return values;
}

std::string FieldReader::string(std::string_view key) const {
  const toml::node* node = table_.get(key);
  if (node == nullptr) refuse(key, "is missing", "a string");
  const auto* text = node->as_string();
  if (text == nullptr) refuse(key, fmt::format("= {} is not a string", quote(*node)), "a string");
  return text->get();
}

void FieldReader::rejectUnknownKeys(std::initializer_list<std::string_view> known) const {
  for (const auto& [key, node] : table_) {
    bool found = false;
    for (std::string_view k : known) found = found || key.str() == k;
    if (!found) {
      std::string list;
      for (std::string_view k : known) list += (list.empty() ? "" : ", ") + std::string(k);
      refuse(key.str(), fmt::format("= {} is not a known key", quote(node)), "keys " + list);
    }
  }
}

FieldReader FieldReader::table(std::string_view key) const {
  const toml::node* node = table_.get(key);
  const std::string name = table_name_.empty() ? std::string(key)
                                               : table_name_ + "." + std::string(key);
  if (node == nullptr || !node->is_table()) {
    throw InputError(fmt::format("{}: [{}] {}: allowed a table [{}]", source_, name,
                                 node == nullptr ? "is missing" : "is not a table", name));
  }
  return FieldReader(*node->as_table(), name, source_);
}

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
