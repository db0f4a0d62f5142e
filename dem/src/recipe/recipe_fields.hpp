// What the pack recipe's readers share: the units its fields are written in (SI, as the DEM
// works in them), the top level as the file holds it, and the helpers for arrays of tables and
// material names. Each table's fields are declared once, in a config::FieldTable, in the file
// that reads it.
#pragma once
#include "sinterbed/config/field_table.hpp"
#include "sinterbed/dem/recipe.hpp"

#include <toml++/toml.h>

#include <cstdint>
#include <functional>
#include <limits>
#include <string>
#include <vector>

namespace sinterbed::dem::recipe_detail {

using config::FieldTable;
using config::Option;
using config::Range;
using config::Unit;
using config::messageText;
using config::quotedText;
using config::shownValue;
namespace unit = config::unit;

inline constexpr double kInf = std::numeric_limits<double>::infinity();
inline constexpr Unit kMetre{"m", 1.0};
inline constexpr Unit kJoule{"J", 1.0};

/// The recipe's top level: its seed and its tables as the file holds them (null where absent).
struct RecipeRoot {
    std::uint64_t seed = 1;
    const toml::array* materials = nullptr;
    const toml::array* walls = nullptr;
    const toml::array* interactions = nullptr;
    const toml::table* pot = nullptr;
    const toml::table* particles = nullptr;
    const toml::table* pour = nullptr;
    const toml::table* settle = nullptr;
    const toml::table* timeStep = nullptr;
    const toml::table* neighbor = nullptr;
    const toml::table* output = nullptr;
    const toml::table* embedding = nullptr;
    const toml::table* checks = nullptr;
    const toml::table* engine = nullptr;
};

/// The entries of an array of tables, or nothing when `node` is no non-empty array of tables.
inline bool tablesOf(const toml::node& node, std::vector<const toml::table*>& out)
{
    const auto* a = node.as_array();
    if (!a || a->empty()) return false;
    for (const auto& e : *a) {
        if (!e.as_table()) return false;
        out.push_back(e.as_table());
    }
    return true;
}

/// "\"glass\", \"wall\"": the names a material field may take.
inline std::string materialNames(const Recipe& r)
{
    std::string names;
    for (const auto& m : r.materials) names += (names.empty() ? "" : ", ") + quotedText(m.name);
    return names;
}

/// The index of material `name` (empty: the first) that field `table`.`key` names; refused
/// naming the materials there are.
inline std::size_t materialIndex(const Recipe& r, const std::string& name, const std::string& table,
                                 const std::string& key)
{
    if (name.empty()) return 0;
    for (std::size_t k = 0; k < r.materials.size(); ++k)
        if (r.materials[k].name == name) return k;
    config::refuseField("", table, key, quotedText(name), "one of " + materialNames(r));
}

} // namespace sinterbed::dem::recipe_detail
