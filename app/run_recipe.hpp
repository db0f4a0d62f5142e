// The `sinterbed run` recipe for a sinter blend: which blend and granule material, how the
// size distribution is prepared (truncation, coarse graining), the pot, the pour and the
// flow. It is turned into a DEM pack recipe (packRecipeToml) that `sinterbed pack` runs,
// written beside the results so that the packing can be rerun by hand.
//
// Format (lengths in mm, as a plant engineer writes them; SI inside):
//   [granulation] blend, material, cut_mm, coarse_graining, within_class, seed
//   [pot]         diameter_mm, bed_height_mm, freeboard_mm
//   [dem]         engine, ranks, normal_law, adhesion, young_modulus_pa, force_fraction, adhesion_range_mm,
//                 wall_friction, rolling_friction, pour_rate_kg_s, drop_height_mm, settle_time_s, embed_fines,
//                 snapshot_interval_s
//   [flow]        velocity_m_s | drive = "suction" (suction_mm_h2o), cell_size_mm, drag, ergun_preset, sphericity,
//                 coupling, dem_time_per_exchange_s, max_exchanges
// Only [granulation] is required; everything else has the pot-grate study's defaults
// (openfoam_case/recipes/base_case.toml shows every key). blend and material are names in
// granulation/ or paths to files, a relative path read beside the recipe.
#pragma once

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

struct RunRecipe {
    std::string source;  // file it came from, for messages
    // [granulation]
    std::string blend = "base_case";
    std::string material = "base_case_sinter";
    double cutSize = 0.5e-3;     // m; 0 = the full distribution
    double coarseGraining = 1.0; // alpha
    // How the DEM spreads sizes inside a sieve class. Default number-log-uniform: the
    // study's 58,089 granules in its 70 x 200 mm column imply a porosity of 0.386 with it
    // and 0.58 with mass-log-uniform (2.4 x more fines by number), so the study's sampler
    // spread numbers, not mass, evenly (README.md, "Base case").
    std::string withinClass = "number-log-uniform";
    std::uint64_t seed = 1;
    // [pot]
    double potDiameter = 0.070;  // m
    double bedHeight = 0.200;    // m, fill height
    double freeboard = 0.100;    // m above the fill height where the pour zone sits at the end
    // [dem]
    std::string normalLaw = "linear-size";
    // The adhesion law: empty = the material's; "capillary" = water bridges from the material's
    // moisture (particle-particle and particle-wall); "force-fraction" = the pot-grate study's
    // constant force fraction (the material's, or dem.force_fraction and dem.adhesion_range_mm).
    std::string adhesion;
    std::optional<double> youngModulus;   // Pa, overrides the material's
    std::optional<double> forceFraction;  // overrides the material's adhesion force fraction
    std::optional<double> adhesionRange;  // m
    std::optional<double> wallFriction;   // default: the granules' own friction
    std::optional<double> rollingFriction; // overrides the material's rolling resistance; 0 = no rolling law
    // Which engine packs the bed: "sinterbed", or "lammps" on `ranks` MPI ranks (for the laws
    // both have: normal_law = "hertz", adhesion = "none", rolling_friction = 0).
    std::string engine = "sinterbed";
    int ranks = 1;
    double pourRate = 1.5;       // kg/s
    double dropHeight = 0.080;   // m: height of the pour zone
    double settleTime = 0.3;     // s of settling after the last batch (at least)
    double settleFastMassFraction = 0; // share of the bed's mass that may still be faster than 0.5 m/s when settled
    bool embedFines = true;      // fines engulfed by granules 4x larger join them (dem [embedding])
    double snapshotInterval = 0; // s of simulated time between pour snapshots (bed/pour/); 0 = none
    // [flow]
    double velocity = 0.68;      // m/s superficial (the study's base-case set point)
    bool suction = false;        // run at 1000 mm H2O instead
    // The suction, Pa; empty: the pot's gradient, 1000 mm H2O x the bed's height / 535 mm.
    std::optional<double> suctionPa;
    double cellSize = 0.0;       // m; 0 = the flow command's default
    std::string drag;            // drag law of the flow (empty: the case generator's default, Gidaspow)
    std::string ergunPreset;     // with drag = "Ergun": ergun | macdonaldSmooth | macdonaldRough
    // The granules' sphericity in the drag (surface of the equal-volume sphere over the granule's);
    // empty: the flow's default, spheres.
    std::optional<double> sphericity;
    // Two-way coupling: the bed advances under drag and gravity until it is at rest (the suction
    // compaction of a soft bed); the rigid bed's flow is run first, for the before-and-after.
    bool twoWay = false;
    std::optional<double> demTimePerExchange;  // s of DEM time per exchange
    std::optional<int> maxExchanges;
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
