// The pack recipe's readers of its tables, one file each by what they read; recipe.cpp
// calls them in order, as the materials, the pot and the particles give the defaults and
// bounds of what follows. Each file also lists its tables for the generated reference.
#pragma once
#include "recipe_fields.hpp"

#include <string>
#include <vector>

namespace sinterbed::dem::recipe_detail {

/// [[materials]] and their [materials.shape] (recipe_materials.cpp).
void readMaterials(const RecipeRoot& root, Recipe& r);
/// [pot] and [particles], and the films the particles' sizes give (recipe_pot_particles.cpp).
void readPotAndParticles(const RecipeRoot& root, Recipe& r);
/// [[walls]]: STL meshes, resolved beside the recipe file SOURCE (recipe_walls.cpp).
void readMeshWalls(const RecipeRoot& root, Recipe& r, const std::string& source);
/// [[interactions]]: the contact laws of each material pair (recipe_interactions.cpp).
void readInteractions(const RecipeRoot& root, Recipe& r);
/// [pour], and whether its targets can end it (recipe_pour.cpp).
void readPour(const RecipeRoot& root, Recipe& r);
/// [settle], [time_step], [neighbor], [output], [embedding], [checks] and [engine]
/// (recipe_run_controls.cpp).
void readRunControls(const RecipeRoot& root, Recipe& r);

std::vector<config::TableDoc> materialDocs();
std::vector<config::TableDoc> potAndParticleDocs();
std::vector<config::TableDoc> meshWallDocs();
std::vector<config::TableDoc> interactionDocs();
std::vector<config::TableDoc> pourDocs();
std::vector<config::TableDoc> runControlDocs();

} // namespace sinterbed::dem::recipe_detail
