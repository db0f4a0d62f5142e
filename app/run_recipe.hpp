// The `sinterbed run` recipe for a sinter blend: which blend and granule material, how the
// size distribution is prepared (truncation, coarse graining), the pot, the pour and the
// flow. It is turned into a DEM pack recipe (packRecipeToml) that `sinterbed pack` runs,
// written beside the results so that the packing can be rerun by hand.
//
// Its tables are [granulation], [pot], [dem] and [flow] (run_recipe_fields.cpp declares every
// field; docs/user-guide/recipe-reference.md is generated from them). Only [granulation] is
// required. blend and material are names in granulation/ or paths, a relative path read beside
// the recipe.
#pragma once

#include "sinterbed/dem/shape/shape_spec.hpp"
#include "sinterbed/granulation/material_set.hpp"
#include "sinterbed/granulation/size_distribution.hpp"

#include <cstdint>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>

namespace sinterbed::app {

struct RunRecipeError : std::invalid_argument {
    using std::invalid_argument::invalid_argument;
};

// The fields of a run recipe, in SI. Their keys, units, ranges, defaults and meanings are
// declared once, in run_recipe_fields.cpp; the constructor sets those defaults.
struct RunRecipe {
    RunRecipe();
    std::string source;  // the file it came from, for messages
    // [granulation]
    std::string blend, material;
    double cutSize;  // m; 0: the full distribution
    double coarseGraining;
    std::string withinClass;
    std::uint64_t seed;
    // [pot], m
    double potDiameter, bedHeight, freeboard;
    // [dem]
    std::string engine;
    int ranks;
    std::string normalLaw;
    std::string adhesion;  // empty: the material's law
    std::optional<double> youngModulus, forceFraction, adhesionRange, wallFriction, rollingFriction;
    double pourRate, dropHeight, settleTime, settleFastMassFraction;
    bool embedFines;
    double snapshotInterval;
    // [flow]
    bool suction;              // drive = "suction"
    double velocity;           // m/s
    std::optional<double> suctionPa;
    std::optional<double> cellSize;  // m; empty: the flow command's default
    std::string drag, ergunPreset;  // empty: the case generator's defaults
    std::optional<double> sphericity;
    bool twoWay;               // coupling = "two-way"
    std::optional<double> demTimePerExchange;
    std::optional<int> maxExchanges;
    // [shape]: the granules' shape, the pack recipe's [materials.shape] (spheres when absent)
    dem::ShapeSpec shape;
};

/// Parse and validate; errors name the file, the key, the value and what is allowed.
RunRecipe parseRunRecipe(const std::string& tomlText, const std::string& source);
RunRecipe loadRunRecipe(const std::filesystem::path& path);

/// Whether a TOML file is a run recipe (has [granulation], or neither [[materials]] nor
/// [[interactions]]) rather than a pack recipe.
bool isRunRecipe(const std::filesystem::path& path);

/// The material and size distribution the recipe asks for, after the overrides,
/// truncation and coarse graining.
struct PreparedGranules {
    granulation::MaterialSet material;
    granulation::SizeDistribution distribution;
    double sauterFull = 0, sauterUsed = 0;  // m: of the blend and of what is packed (published class-mean rule)
};
PreparedGranules prepareGranules(const RunRecipe& r);

/// The DEM pack recipe (TOML text, SI units) for the recipe's pour.
std::string packRecipeToml(const RunRecipe& r, const PreparedGranules& g);

}  // namespace sinterbed::app
