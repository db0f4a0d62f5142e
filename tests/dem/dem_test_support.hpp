// Small builders shared by the DEM tests: one material, one interaction.
#pragma once
#include "sinterbed/dem/pour/pour_settle.hpp"
#include "sinterbed/dem/recipe.hpp"
#include "sinterbed/dem/system.hpp"

#include <memory>
#include <string>
#include <vector>

namespace sinterbed::dem::testing {

struct PairSetup {
    std::string normal = "hertz";
    std::string tangential = "history";
    std::string rolling = "none";
    std::string adhesion = "none";
    LawParams adhesionParams{"adhesion"};
    LawParams normalParams{"normal"};
    bool adhesionOnWalls = true; ///< false: walls get adhesion "none"
    double E = 1e7, nu = 0.25, rho = 2500, e = 0.77, mu = 0.39, mur = 0.0;
};

inline InteractionSpec makeSpec(const PairSetup& s, PairKind kind)
{
    InteractionSpec spec;
    spec.kind = kind;
    Material m{"m", s.rho, s.E, s.nu, 0.0};
    spec.props.youngsEff = effectiveYoungs(m, m);
    spec.props.shearEff = effectiveShear(m, m);
    spec.props.youngsSeries = 0.5 * m.youngsModulus; // E in series with itself
    spec.props.restitution = s.e;
    spec.props.friction = s.mu;
    spec.props.rollingFriction = s.mur;
    spec.props.wall = kind == PairKind::ParticleWall;
    spec.normal = {s.normal, s.normalParams};
    spec.tangential = {s.tangential, LawParams("tangential")};
    spec.rolling = {s.rolling, LawParams("rolling")};
    if (kind == PairKind::ParticleWall && !s.adhesionOnWalls) spec.adhesion = {"none", LawParams("adhesion")};
    else spec.adhesion = {s.adhesion, s.adhesionParams};
    return spec;
}

/// A system with one material used by particles and walls alike.
inline std::unique_ptr<DemSystem> makeSystem(const PairSetup& s, double liquidFraction = 0.0)
{
    auto sys = std::make_unique<DemSystem>();
    sys->materials.push_back(Material{"m", s.rho, s.E, s.nu, liquidFraction});
    sys->interactions.resize(1);
    sys->interactions.set(0, 0, makeSpec(s, PairKind::ParticleParticle));
    sys->interactions.set(0, 0, makeSpec(s, PairKind::ParticleWall));
    sys->gravity = Vec3::Zero();
    sys->checkInterval = 0;
    return sys;
}

/// Every particle's id, position, velocity and angular velocity, in store order: two runs
/// are on the same trajectory when these are equal bit for bit.
inline std::vector<double> trajectoryState(const DemSystem& s)
{
    std::vector<double> out;
    for (std::size_t i = 0; i < s.p.size(); ++i) {
        out.push_back(s.p.id[i]);
        for (int k = 0; k < 3; ++k) out.insert(out.end(), {s.p.x[i][k], s.p.v[i][k], s.p.w[i][k]});
    }
    return out;
}

/// Polydisperse glass beads (2-4 mm, 60/40 by mass) raining into a 30 mm cylinder, 400 of
/// them, then 0.05 s of settling: within 3000 steps there are pair, bottom and side-wall
/// contacts, sliding and sticking, list rebuilds and re-sorts. `interactionExtra` holds
/// further lines of the glass-glass interaction (a rolling law, say).
inline std::string smallGlassPour(int seed, const std::string& interactionExtra = "")
{
    return "seed = " + std::to_string(seed) + R"(
[[materials]]
name = "glass"
density = 2500
youngs_modulus = 1e7
poisson_ratio = 0.25
[[interactions]]
materials = ["glass", "glass"]
restitution = 0.77
friction = 0.39
)" + interactionExtra + R"(
[pot]
diameter = 0.03
height = 0.06
[particles]
material = "glass"
sieve = [ { lower = 0.002, upper = 0.003, mass_fraction = 0.6 },
          { lower = 0.003, upper = 0.004, mass_fraction = 0.4 } ]
[pour]
zone_bottom = 0.03
mass_rate = 0.5
batch_interval = 0.01
target_count = 400
[settle]
min_time = 0.05
max_time = 0.05
)";
}

/// A pour built from recipe text, as `sinterbed pack` builds it.
struct RecipePour {
    Recipe recipe;
    DemSystem sys;
    std::unique_ptr<PourSettle> pour;
    explicit RecipePour(const std::string& text, std::size_t parallelMin = 2000, bool fused = true)
        : recipe(parseRecipe(text))
    {
        buildSystem(recipe, sys);
        sys.parallelMin = parallelMin;
        sys.fusedKernel = fused;
        pour = std::make_unique<PourSettle>(sys, recipe.pour, recipe.settle, recipe.sampler(), recipe.seed);
    }
};

} // namespace sinterbed::dem::testing
