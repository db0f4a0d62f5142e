// The run's controls: [settle], [time_step], [neighbor], [output], [embedding], [checks] and
// [engine], each optional, with the checks that tie them together.
#include "recipe_readers.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

namespace sinterbed::dem::recipe_detail {
namespace {

// [settle]: when the settled bed is still enough to end the run.
void readSettle(Section& top, Recipe& r)
{
    Section settle = top.sub("settle", false);
    SettleSpec& S = r.settle;
    S.minTime = settle.number("min_time", 0.0, kMaxSimulatedTime, 0.0, "s");
    S.maxTime = settle.number("max_time", S.minTime, kMaxSimulatedTime, std::max(S.minTime, 2.0), "s (>= min_time)");
    S.kineticEnergyPerParticle = settle.number("kinetic_energy_per_particle", 0.0, 1.0, 1e-9, "J");
    S.maxSpeed = settle.number("max_speed", 0.0, 100.0, 1e-3, "m/s");
    S.fastMassFraction = settle.number("fast_mass_fraction", 0.0, 0.01, 0.0,
                                       "(share of the bed's mass allowed at or above max_speed)");
    S.checkInterval = settle.number("check_interval", 1e-6, 100.0, 0.01, "s");
    settle.finish();
}

// [time_step]: the criteria of the step, or a fixed one; the speed the contact time is taken at.
void readTimeStep(Section& top, Recipe& r)
{
    Section ts = top.sub("time_step", false);
    r.safetyRayleigh = ts.number("safety_rayleigh", 1e-3, 1.0, 0.15);
    r.safetyContact = ts.number("safety_contact", 1e-3, 1.0, 0.1);
    r.fixedTimeStep = ts.zeroOrNumber("fixed", kMinFixedTimeStep, 1.0, "s (0 = from the criteria)");
    r.impactSpeed = ts.number("impact_speed", 0.0, 1000.0, std::sqrt(2 * 9.81 * r.potHeight) - r.pour.initialVelocity.z(), "m/s");
    ts.finish();
}

// [neighbor] and [output]: the list skin, checkpoints, the VTP file and pour snapshots.
void readNeighborAndOutput(Section& top, Recipe& r)
{
    Section nb = top.sub("neighbor", false);
    r.skinFraction = nb.number("skin", 0.01, 10.0, 0.25, "(fraction of the smallest diameter)");
    nb.finish();

    Section out = top.sub("output", false);
    r.checkpointInterval =
        out.zeroOrNumber("checkpoint_interval", kMinOutputInterval, kMaxSimulatedTime, "s of simulated time (0 = end only)");
    r.writeVtp = out.boolean("vtp", true);
    r.snapshotInterval = out.zeroOrNumber("snapshot_interval", kMinOutputInterval, kMaxSimulatedTime,
                                          "s of simulated time between particle snapshots in pour/ (0 = none)");
    out.finish();
}

// [embedding] and [checks]: fines joining their hosts, and the blow-up limits.
void readEmbeddingAndChecks(Section& top, Recipe& r)
{
    Section emb = top.sub("embedding", false);
    r.embedding.enabled = emb.boolean("enabled", false);
    r.embedding.minSizeRatio = emb.number("min_size_ratio", 1.5, 1e3, 4.0, "(host radius / fine radius)");
    r.embedding.overlapOfRadius = emb.number("overlap_of_radius", 0.1, 2.0, 1.0, "(overlap / fine radius)");
    emb.finish();

    Section chk = top.sub("checks", false);
    r.maxOverlapRatio = chk.number("max_overlap_ratio", 1e-3, 10.0, 0.3, "(overlap / smaller radius)");
    r.maxSpeed = chk.number("max_speed", 0.0, 1e4, 0.0, "m/s (0 = automatic)");
    chk.finish();
}

// [engine]: which engine packs the bed, on how many ranks.
void readEngine(Section& top, Recipe& r)
{
    Section eng = top.sub("engine", false);
    r.engine.kind = eng.text("kind", {"sinterbed", "lammps"}, std::string("sinterbed"));
    r.engine.ranks = static_cast<int>(eng.integer("ranks", 1, 4096, 1));
    eng.finish();
    if (r.engine.kind == "sinterbed" && r.engine.ranks != 1)
        throw RecipeError(fmt::format("engine.ranks = {}: MPI ranks are for engine.kind = \"lammps\"; this engine "
                                      "runs on threads (sinterbed pack --threads N)",
                                      r.engine.ranks));
}

} // namespace

void readRunControls(Section& top, Recipe& r)
{
    readSettle(top, r);
    readTimeStep(top, r);
    readNeighborAndOutput(top, r);
    readEmbeddingAndChecks(top, r);
    readEngine(top, r);
    if (r.embedding.enabled && r.embedding.overlapOfRadius >= r.maxOverlapRatio)
        throw RecipeError(fmt::format("embedding.overlap_of_radius = {}: must be below checks.max_overlap_ratio = {} "
                                      "(the overlap check would stop the run before a fine is embedded)",
                                      r.embedding.overlapOfRadius, r.maxOverlapRatio));
}

} // namespace sinterbed::dem::recipe_detail
