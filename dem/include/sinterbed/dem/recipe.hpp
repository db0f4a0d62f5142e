// The pack recipe (TOML): every field is declared once, in the table that reads it, and
// an error names the field, the value and what is allowed. `sinterbed reference` lists the
// fields (packRecipeDocs); benchmarks/dem/ holds example recipes.
#pragma once
#include "sinterbed/config/field.hpp"
#include "sinterbed/dem/shape/shape_spec.hpp"
#include "sinterbed/dem/contact/interaction.hpp"
#include "sinterbed/dem/pour/pour_settle.hpp"
#include "sinterbed/dem/size_sampler.hpp"
#include "sinterbed/dem/system.hpp"
#include "sinterbed/dem/wall/mesh_wall.hpp"

#include <memory>
#include <string>
#include <vector>

namespace sinterbed::dem {

/// The pot a recipe's [pot] table may describe (m): from a 1 mm tube to a 10 m wide,
/// 100 m tall vessel. A bed file's stored recipe is held to the same range when its pot is
/// read back (readBedFile, `sinterbed analyse`).
inline constexpr double kMinPotDiameter = 1e-3, kMaxPotDiameter = 10.0;
inline constexpr double kMinPotHeight = 1e-3, kMaxPotHeight = 100.0;

/// The shortest fixed time step ([time_step] fixed, s). A pack needs about a second of
/// simulated time, so a nanosecond step is already 10^9 steps; buildSystem also refuses a
/// fixed step below kMinStepOfCriteria of the contact and Rayleigh times.
inline constexpr double kMinFixedTimeStep = 1e-9;
/// The smallest share of the shorter of the Rayleigh and contact times a fixed step may be:
/// the smallest step that time_step.safety_rayleigh and safety_contact (>= 1e-3) allow. A
/// shorter step resolves no contact better and only makes the pack longer.
inline constexpr double kMinStepOfCriteria = 1e-3;
/// The longest span of simulated time a recipe may ask for (s): a settle, and the shortest
/// pour its target and mass rate allow. A pot settles within seconds; the run recipe's
/// longest settle is 400 s.
inline constexpr double kMaxSimulatedTime = 1e4;
/// The shortest interval between checkpoints or pour snapshots (s, when not 0 = none): a
/// file every millisecond of simulated time is already a thousand files per second.
inline constexpr double kMinOutputInterval = 1e-3;

struct Recipe {
    std::string text;   ///< the TOML source, stored in outputs and checkpoints
    std::string source; ///< the file it was read from, which its messages start with
    std::uint64_t seed = 1;
    std::vector<Material> materials;
    /// Each material's granule shape ([materials.shape]; spheres where absent).
    std::vector<ShapeSpec> shapes;
    bool shaped() const
    {
        for (const ShapeSpec& s : shapes)
            if (s.kind != ShapeKind::Sphere) return true;
        return false;
    }
    struct InteractionEntry {
        std::size_t a = 0, b = 0;
        InteractionSpec spec;
    };
    std::vector<InteractionEntry> interactions;
    // pot
    double potDiameter = 0.07, potHeight = 0.2;
    std::size_t wallMaterial = 0, gridMaterial = 0, topMaterial = 0;
    bool topPlane = false;
    // walls from STL files ([[walls]]), besides the pot's grid, cylinder and top plane
    struct MeshWallEntry {
        std::string file;       ///< as written in the recipe
        std::string resolved;   ///< the path read (relative paths are taken from the recipe's folder)
        std::size_t material = 0;
        double scale = 1.0;     ///< metres per STL unit
        MeshWall::Sides sides = MeshWall::Sides::Both;
        std::shared_ptr<const StlMesh> mesh;
    };
    std::vector<MeshWallEntry> meshWalls;
    // particles
    std::size_t particleMaterial = 0;
    double diameter = 0; ///< > 0: monodisperse
    std::vector<SieveSampler::SizeClass> sieve;
    SieveSampler::WithinClass withinClass = SieveSampler::WithinClass::NumberLogUniform;
    PourSpec pour;
    SettleSpec settle;
    // time step
    double safetyRayleigh = 0.15, safetyContact = 0.1, fixedTimeStep = 0, impactSpeed = 0;
    // neighbour search
    double skinFraction = 0.25; ///< of the smallest diameter
    // outputs
    double checkpointInterval = 0; ///< s of simulated time, 0 = only at the end / on Ctrl-C
    bool writeVtp = true;
    /// s of simulated time between particle snapshots (OUTDIR/pour/pour_NNNNNN.vtp and
    /// pour.pvd, a ParaView time series of the pour); 0 = none
    double snapshotInterval = 0;
    // blow-up checks
    double maxOverlapRatio = 0.3, maxSpeed = 0;
    // fines engulfed by much larger granules join them
    DemSystem::Embedding embedding;
    /// [engine]: which engine packs the bed. "lammps" writes the recipe as a LAMMPS deck and
    /// runs it on `ranks` MPI ranks (dem/lammps/), for laws both engines have.
    struct Engine {
        std::string kind = "sinterbed";
        int ranks = 1;
        /// This engine's force loop: Auto takes the fused loop where the interactions allow it
        /// (with constant coefficients for a bed of one size), FusedPerPair the fused loop with
        /// per-pair coefficients, Generic the law-by-law path (DemSystem::fusedKernel,
        /// uniformFastPath).
        enum class ForceLoop { Auto, FusedPerPair, Generic } forceLoop = ForceLoop::Auto;
    } engine;

    std::shared_ptr<const SizeSampler> sampler() const;
};

/// Parse and validate. Every RecipeError starts with `source` (the file's path), so that a
/// message names the file as well as the field, the value and what is allowed; string
/// values are shown escaped and cut (config::messageText).
Recipe parseRecipe(const std::string& tomlText, const std::string& source = "recipe");
/// parseRecipe of the file at `path`, its messages starting with `path`.
Recipe loadRecipe(const std::string& path);

/// The pack recipe's tables, each field with its unit, range, default and meaning.
std::vector<config::TableDoc> packRecipeDocs();

/// Whether two recipe texts give the same run: equal once parsed, so comments, blank lines,
/// key order and number spelling (1e5 or 100000.0) do not count. Texts that do not parse
/// are the same only when byte-equal.
bool sameRecipeInputs(const std::string& a, const std::string& b);

/// Materials, interactions, walls, domain, skin, time step and limits.
/// Returns a one-line description of the chosen time step. Throws RecipeError for a
/// time_step.fixed below kMinStepOfCriteria of the Rayleigh or contact time.
std::string buildSystem(const Recipe& r, DemSystem& sys);

} // namespace sinterbed::dem
