// The run's controls: [settle], [time_step], [neighbor], [output], [embedding], [checks] and
// [engine], each optional, with the checks that tie them together.
#include "recipe_readers.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace sinterbed::dem::recipe_detail {
namespace {

// An interval of simulated time: 0 is the field's "none", a tiny positive value is no "none"
// but an interval no run could take.
const Range kOutputInterval{kMinOutputInterval, kMaxSimulatedTime, false, false, true};

struct SettleFields : SettleSpec {
    std::optional<double> maxTimeGiven;
};

const FieldTable<SettleFields>& settleTable()
{
    using F = SettleFields;
    static const FieldTable<F> t = [] {
        FieldTable<F> t("settle", "when the poured bed is still enough to end the run");
        t.number("min_time", &F::minTime, unit::second, Range{0.0, kMaxSimulatedTime}, 0.0,
                 "the shortest settle");
        t.number("max_time", &F::maxTimeGiven, unit::second, Range{0.0, kMaxSimulatedTime}, "2 s, or min_time if longer",
                 "the longest settle (at least min_time); the run ends there, at rest or not");
        t.number("kinetic_energy_per_particle", &F::kineticEnergyPerParticle, kJoule, Range{0.0, 1.0}, 1e-9,
                 "at rest when the mean kinetic energy per particle is below this");
        t.number("max_speed", &F::maxSpeed, unit::metrePerSecond, Range{0.0, 100.0}, 1e-3,
                 "and the particles (but fast_mass_fraction of the mass) are slower than this");
        t.number("fast_mass_fraction", &F::fastMassFraction, unit::none, Range{0.0, 0.01}, 0.0,
                 "share of the bed's mass allowed at or above max_speed (fines still falling through the pores)");
        t.number("check_interval", &F::checkInterval, unit::second, Range{1e-6, 100.0}, 0.01,
                 "simulated time between rest checks");
        return t;
    }();
    return t;
}

const FieldTable<Recipe>& timeStepTable()
{
    static const FieldTable<Recipe> t = [] {
        FieldTable<Recipe> t("time_step", "the time step: criteria, or a fixed step");
        t.number("safety_rayleigh", &Recipe::safetyRayleigh, unit::none, Range{1e-3, 1.0}, 0.15,
                 "the step's share of the smallest particles' Rayleigh time");
        t.number("safety_contact", &Recipe::safetyContact, unit::none, Range{1e-3, 1.0}, 0.1,
                 "the step's share of their Hertz contact time at impact_speed");
        t.number("fixed", &Recipe::fixedTimeStep, unit::second, Range{kMinFixedTimeStep, 1.0, false, false, true}, 0.0,
                 "a fixed step (0: from the criteria); at least 0.001 of the Rayleigh and contact times");
        t.number(
            "impact_speed", [](Recipe& r, double v) { r.impactSpeed = v; }, unit::metrePerSecond, Range{0.0, 1000.0},
            "the fall from the pot's height plus the pour's initial speed",
            "the speed the contact time is taken at");
        return t;
    }();
    return t;
}

const FieldTable<Recipe>& neighborTable()
{
    static const FieldTable<Recipe> t = [] {
        FieldTable<Recipe> t("neighbor", "the neighbour lists");
        t.number("skin", &Recipe::skinFraction, unit::none, Range{0.01, 10.0}, 0.25,
                 "the lists' skin as a fraction of the smallest diameter");
        return t;
    }();
    return t;
}

const FieldTable<Recipe>& outputTable()
{
    static const FieldTable<Recipe> t = [] {
        FieldTable<Recipe> t("output", "checkpoints and files");
        t.number("checkpoint_interval", &Recipe::checkpointInterval, unit::second, kOutputInterval, 0.0,
                 "simulated time between checkpoints (0: at the end and on Ctrl-C only)");
        t.flag("vtp", &Recipe::writeVtp, true, "write the packed bed as bed.vtp for ParaView");
        t.number("snapshot_interval", &Recipe::snapshotInterval, unit::second, kOutputInterval, 0.0,
                 "simulated time between particle snapshots in pour/, a ParaView time series (0: none)");
        return t;
    }();
    return t;
}

const FieldTable<DemSystem::Embedding>& embeddingTable()
{
    using E = DemSystem::Embedding;
    static const FieldTable<E> t = [] {
        FieldTable<E> t("embedding", "fines engulfed by much larger granules join them");
        t.flag("enabled", &E::enabled, false, "whether fines join their hosts");
        t.number("min_size_ratio", &E::minSizeRatio, unit::none, Range{1.5, 1e3}, 4.0,
                 "the least host radius over fine radius");
        t.number("overlap_of_radius", &E::overlapOfRadius, unit::none, Range{0.1, 2.0}, 1.0,
                 "the overlap, over the fine's radius, at which it joins (below checks.max_overlap_ratio)");
        return t;
    }();
    return t;
}

const FieldTable<Recipe>& checksTable()
{
    static const FieldTable<Recipe> t = [] {
        FieldTable<Recipe> t("checks", "the blow-up limits that stop a run");
        t.number("max_overlap_ratio", &Recipe::maxOverlapRatio, unit::none, Range{1e-3, 10.0}, 0.3,
                 "the largest overlap over the smaller radius");
        t.number("max_speed", &Recipe::maxSpeed, unit::metrePerSecond, Range{0.0, 1e4}, 0.0,
                 "the largest particle speed (0: five times the larger of 1 m/s and the impact speed)");
        return t;
    }();
    return t;
}

const FieldTable<Recipe::Engine>& engineTable()
{
    using E = Recipe::Engine;
    static const FieldTable<E> t = [] {
        FieldTable<E> t("engine", "which engine packs the bed");
        t.choice("kind", &E::kind, {{"sinterbed", std::string("sinterbed")}, {"lammps", std::string("lammps")}},
                 std::string("sinterbed"),
                 "this engine, or LAMMPS (the recipe written as a LAMMPS deck, for the laws both engines have)");
        t.whole("ranks", &E::ranks, Range{1, 4096}, 1, "MPI ranks (lammps only; this engine runs on threads)");
        t.choice("force_loop", &E::forceLoop,
                 {{"auto", E::ForceLoop::Auto}, {"fused-per-pair", E::ForceLoop::FusedPerPair},
                  {"generic", E::ForceLoop::Generic}},
                 E::ForceLoop::Auto,
                 "this engine's force loop: the fused loop where the interactions allow it (one-size beds with "
                 "constant coefficients), the fused loop with per-pair coefficients, or the law-by-law path; "
                 "all give the same forces to rounding");
        return t;
    }();
    return t;
}

void readSettle(const RecipeRoot& root, Recipe& r)
{
    SettleFields f;
    settleTable().applyDefaults(f);
    settleTable().read(root.settle, f, "");
    if (f.maxTimeGiven && *f.maxTimeGiven < f.minTime)
        config::refuseField("", "settle", "max_time", config::numberText(*f.maxTimeGiven),
                            fmt::format("[{}, {}] s (at least min_time)", config::numberText(f.minTime),
                                        config::numberText(kMaxSimulatedTime)));
    r.settle = f;
    r.settle.maxTime = f.maxTimeGiven.value_or(std::max(f.minTime, 2.0));
}

// [time_step]: the criteria of the step, or a fixed one; the speed the contact time is taken at.
void readTimeStep(const RecipeRoot& root, Recipe& r)
{
    timeStepTable().applyDefaults(r);
    r.impactSpeed = std::sqrt(2 * 9.81 * r.potHeight) - r.pour.initialVelocity.z();
    timeStepTable().read(root.timeStep, r, "");
}

void readEngine(const RecipeRoot& root, Recipe& r)
{
    engineTable().applyDefaults(r.engine);
    const config::GivenKeys given = engineTable().read(root.engine, r.engine, "");
    if (r.engine.kind == "lammps" && given.count("force_loop"))
        config::refuseField("", "engine", "force_loop", shownValue(*root.engine->get("force_loop")),
                            "only with kind = \"sinterbed\" (LAMMPS runs its own pair style)");
    if (r.engine.kind == "sinterbed" && r.engine.ranks != 1)
        throw RecipeError(fmt::format("engine.ranks = {}: MPI ranks are for engine.kind = \"lammps\"; this engine "
                                      "runs on threads (sinterbed pack --threads N)",
                                      r.engine.ranks));
}

} // namespace

void readRunControls(const RecipeRoot& root, Recipe& r)
{
    readSettle(root, r);
    readTimeStep(root, r);
    for (const auto* table : {&neighborTable(), &outputTable(), &checksTable()}) table->applyDefaults(r);
    neighborTable().read(root.neighbor, r, "");
    outputTable().read(root.output, r, "");
    checksTable().read(root.checks, r, "");
    embeddingTable().applyDefaults(r.embedding);
    embeddingTable().read(root.embedding, r.embedding, "");
    readEngine(root, r);
    if (r.embedding.enabled && r.embedding.overlapOfRadius >= r.maxOverlapRatio)
        throw RecipeError(fmt::format("embedding.overlap_of_radius = {}: must be below checks.max_overlap_ratio = {} "
                                      "(the overlap check would stop the run before a fine is embedded)",
                                      r.embedding.overlapOfRadius, r.maxOverlapRatio));
}

std::vector<config::TableDoc> runControlDocs()
{
    return {{"[settle]", settleTable().docs()},       {"[time_step]", timeStepTable().docs()},
            {"[neighbor]", neighborTable().docs()},   {"[output]", outputTable().docs()},
            {"[embedding]", embeddingTable().docs()}, {"[checks]", checksTable().docs()},
            {"[engine]", engineTable().docs()}};
}

} // namespace sinterbed::dem::recipe_detail
