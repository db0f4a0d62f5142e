// The pack recipe's readers of its tables, one file each by what they read; recipe.cpp
// calls them in order, as the pot and the particles give the defaults of what follows.
#pragma once
#include "sinterbed/dem/recipe.hpp"
#include "recipe_section.hpp"

#include <optional>
#include <string>

namespace sinterbed::dem::recipe_detail {

/// The index of the material that field KEY of S names (recipe_materials.cpp).
std::size_t materialIndex(const Recipe& r, Section& s, const std::string& key, std::optional<std::string> fallback);

/// [[materials]] and their [materials.shape] (recipe_materials.cpp).
void readMaterials(Section& top, Recipe& r);
/// [[walls]]: STL meshes, resolved beside the recipe file SOURCE (recipe_walls.cpp).
void readMeshWalls(Section& top, Recipe& r, const std::string& source);
/// [[interactions]]: the contact laws of each material pair (recipe_interactions.cpp).
void readInteractions(Section& top, Recipe& r);
/// [pour], and whether its targets can end it (recipe_pour.cpp).
void readPour(Section& top, Recipe& r);
/// [settle], [time_step], [neighbor], [output], [embedding], [checks] and [engine]
/// (recipe_run_controls.cpp).
void readRunControls(Section& top, Recipe& r);

} // namespace sinterbed::dem::recipe_detail
