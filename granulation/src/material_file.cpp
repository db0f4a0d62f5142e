#include "sinterbed/granulation/material_file.hpp"

#include <fmt/format.h>

#include <limits>

#include "sinterbed/granulation/input_error.hpp"
#include "sinterbed/config/message_text.hpp"
#include "file_fields_detail.hpp"
#include "toml_text.hpp"

namespace sinterbed::granulation {

using config::messageText;
namespace {

using detail::MaterialFields;

constexpr std::string_view kLawNames =
    "\"none\", \"constant_force_fraction\", \"linear_cohesion\", \"jkr_cohesion\", "
    "\"capillary_bridge\"";

[[noreturn]] void refuseGiven(const std::string& source, const std::string& field, std::string_view allowed) {
  throw InputError(fmt::format("{}: {} is given: allowed {}", source, field, allowed));
}

// The [adhesion] table without its law key, which the law's own table then reads.
toml::table withoutLaw(const toml::table& t) {
  toml::table rest = t;
  rest.erase("law");
  return rest;
}

template <class Law>
Law readLaw(const config::FieldTable<Law>& table, const toml::table& adhesion, const std::string& source,
            config::GivenKeys* given = nullptr) {
  Law law;
  const toml::table rest = withoutLaw(adhesion);
  const config::GivenKeys keys = table.read(&rest, law, source);
  if (given) *given = keys;
  return law;
}

// A capillary bridge of a moist material takes its water from the granules (bridge_fraction);
// without moisture it has a fixed volume. Each form refuses the other's key.
CapillaryBridge readBridge(const toml::table& adhesion, bool moist, const std::string& source) {
  config::GivenKeys given;
  CapillaryBridge b = readLaw(detail::capillaryBridgeTable(), adhesion, source, &given);
  if (moist && given.count("bridge_volume_mm3"))
    refuseGiven(source, "adhesion.bridge_volume_mm3",
                "only for a material without material.moisture_percent (a moist material's bridges take "
                "adhesion.bridge_fraction of each granule's free water)");
  if (!moist && given.count("bridge_fraction"))
    refuseGiven(source, "adhesion.bridge_fraction",
                "only with material.moisture_percent (without it a bridge has the fixed adhesion.bridge_volume_mm3)");
  if (!moist && !given.count("bridge_volume_mm3"))
    config::refuseMissing(source, "adhesion", "bridge_volume_mm3", "a number in (0, 1000] mm3");
  if (moist) b.bridge_volume_m3 = 0.0;
  return b;
}

AdhesionLaw readAdhesion(const toml::table& adhesion, bool moist, const std::string& source) {
  const toml::node* lawNode = adhesion.get("law");
  if (!lawNode) config::refuseMissing(source, "adhesion", "law", std::string(kLawNames));
  if (!lawNode->is_string())
    throw InputError(fmt::format("{}: adhesion.law = {} is not a string: allowed {}", source,
                                 messageText(lawNode->is_table() ? "a table" : "a value"), kLawNames));
  const std::string law = lawNode->as_string()->get();
  if (law == "none") {
    for (const auto& [key, node] : adhesion)
      if (key.str() != "law")
        throw InputError(fmt::format("{}: unknown key adhesion.{}: allowed law alone (law \"none\" takes no other key)", source,
                                     messageText(key.str())));
    return NoAdhesion{};
  }
  if (law == "constant_force_fraction") return readLaw(detail::forceFractionTable(), adhesion, source);
  if (law == "linear_cohesion") return readLaw(detail::linearCohesionTable(), adhesion, source);
  if (law == "jkr_cohesion") return readLaw(detail::jkrCohesionTable(), adhesion, source);
  if (law == "capillary_bridge") return readBridge(adhesion, moist, source);
  throw InputError(fmt::format("{}: adhesion.law = \"{}\": allowed {}", source, messageText(law), kLawNames));
}

const toml::table* fileTable(const toml::table& root, const char* name, const std::string& source) {
  const toml::node* node = root.get(name);
  if (node == nullptr || !node->is_table())
    throw InputError(fmt::format("{}: [{}] {}: allowed a table [{}]", source, name,
                                 node == nullptr ? "is missing" : "is not a table", name));
  return node->as_table();
}

MaterialSet materialOf(const MaterialFields& f, const std::string& source) {
  MaterialSet set = f;
  if (f.moisture_percent) {
    if (!f.free_water_fraction)
      config::refuseMissing(source, "material", "free_water_fraction", "[0, 1]");
    set.moisture = Moisture{*f.moisture_percent, *f.free_water_fraction};
  } else if (f.free_water_fraction) {
    refuseGiven(source, "material.free_water_fraction",
                "only with material.moisture_percent (the share is of the moisture)");
  }
  return set;
}

}  // namespace

MaterialSet parseMaterialToml(std::string_view toml_text, const std::string& source) {
  const toml::table root = detail::parseToml(toml_text, source);
  for (const auto& [key, node] : root)
    if (key.str() != "material" && key.str() != "adhesion")
      throw InputError(fmt::format("{}: unknown table [{}]: allowed [material], [adhesion]", source,
                                   messageText(key.str())));
  try {
    MaterialFields fields;
    detail::materialTable().read(fileTable(root, "material", source), fields, source);
    MaterialSet set = materialOf(fields, source);
    // A green granule material that declares its moisture and no law bonds by its water.
    if (set.moisture && !root.contains("adhesion")) {
      set.adhesion = CapillaryBridge{kWaterSurfaceTension_n_m, 0.0, 0.0};
    } else {
      set.adhesion = readAdhesion(*fileTable(root, "adhesion", source), set.moisture.has_value(), source);
    }
    return set;
  } catch (const config::ConfigError& e) {
    throw InputError(e.what());
  }
}

MaterialSet loadMaterialFile(const std::filesystem::path& path) {
  return parseMaterialToml(detail::readTextFile(path.string()), path.string());
}

MaterialSet loadMaterialByName(std::string_view name, const std::filesystem::path& dir) {
  return loadMaterialFile(findNamedFile(dir, name, "material"));
}

}  // namespace sinterbed::granulation
