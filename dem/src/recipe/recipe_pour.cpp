// [pour]: the insertion zone, the mass rate and the targets that end the pour.
#include "recipe_readers.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>
#include <optional>

namespace sinterbed::dem::recipe_detail {
namespace {

// A pour ends when one of its targets is reached, so one that no target can end never ends:
// the pot cannot hold the count or the mass (even as solid without pores), or the mass rate
// needs longer than kMaxSimulatedTime to deliver it. A target height (below the zone) can
// always be reached, and its mass is not known before the pour.
void requireReachablePour(const Recipe& r, double dmin)
{
    const PourSpec& P = r.pour;
    if (P.targetHeight > 0) return;
    const double density = r.materials[r.particleMaterial].density;
    const double potVolume = M_PI * 0.25 * r.potDiameter * r.potDiameter * r.potHeight;
    const double smallestMass = density * M_PI / 6 * dmin * dmin * dmin;
    // The least mass each target needs, and whether the pot can hold it.
    const double countMass = P.targetCount > 0 ? static_cast<double>(P.targetCount) * smallestMass : kInf;
    const double massMass = P.targetMass > 0 ? P.targetMass : kInf;
    const bool countFits = countMass <= density * potVolume, massFits = massMass <= density * potVolume;
    if (!countFits && !massFits) {
        std::string what;
        if (P.targetCount > 0)
            what = fmt::format("pour.target_count = {}: {} particles of at least {:g} mm hold {:.4g} m3 of solid",
                               P.targetCount, P.targetCount, 1e3 * dmin, countMass / density);
        if (P.targetMass > 0)
            what += fmt::format("{}pour.target_mass = {:g} kg: {:.4g} m3 of solid", what.empty() ? "" : "; ",
                                P.targetMass, P.targetMass / density);
        throw RecipeError(fmt::format("{}, more than the whole pot holds ({:.4g} m3, {:g} m wide and {:g} m tall, "
                                      "with no pores at all): the pour would never reach its target",
                                      what, potVolume, r.potDiameter, r.potHeight));
    }
    const double leastMass = std::min(countMass, massMass);
    if (leastMass / P.massRate > kMaxSimulatedTime)
        throw RecipeError(fmt::format("pour.mass_rate = {:g} kg/s: the pour's target ({:.4g} kg at the least) would take "
                                      "{:.4g} s of simulated time to pour, more than {:g} s: raise the mass rate",
                                      P.massRate, leastMass, leastMass / P.massRate, kMaxSimulatedTime));
}

struct PourFields {
    std::optional<double> zoneRadius, zoneTop, zoneBottom, targetMass, targetHeight;
    std::optional<std::uint64_t> targetCount;
    double massRate = 0, batchInterval = 0, initialVelocity = 0, followGap = 0;
    int maxAttempts = 0;
};

// The zone's bounds follow from the pot and the largest particle; readPour holds each
// field to them after the table's own ranges.
const FieldTable<PourFields>& pourTable()
{
    using F = PourFields;
    static const FieldTable<F> t = [] {
        FieldTable<F> t("pour", "how the particles are poured: a zone above the bed, a mass rate, and targets");
        const Range length{0.0, kMaxPotHeight};
        t.number("zone_radius", &F::zoneRadius, kMetre, length, "the pot's radius less 0.6 of the largest diameter",
                 "radius of the insertion zone, from half the largest diameter to the pot's radius");
        t.number("zone_top", &F::zoneTop, kMetre, length, "the pot's height less 0.6 of the largest diameter",
                 "top of the insertion zone, from the largest diameter to the pot's height");
        t.number("zone_bottom", &F::zoneBottom, kMetre, length, "0.04 m below the pot's height (at least 0)",
                 "bottom of the insertion zone, at most zone_top less the largest diameter");
        t.number("mass_rate", &F::massRate, unit::kilogramPerSecond, Range{1e-12, 1e6}, 0.0,
                 "the mass poured per second").required();
        t.number("batch_interval", &F::batchInterval, unit::second, Range{1e-6, 100.0}, 0.035,
                 "time between batches of inserted particles");
        t.number("initial_velocity", &F::initialVelocity, unit::metrePerSecond, Range{-100.0, 0.0}, -1.0,
                 "vertical velocity the particles start with (<= 0: downwards)");
        t.whole("max_attempts", &F::maxAttempts, Range{1, 1e6}, 200,
                "random tries to place a particle before it waits for the next batch");
        t.whole("target_count", &F::targetCount, Range{1, 1e8}, "none", "stop pouring at this many particles");
        t.number("target_mass", &F::targetMass, Unit{"kg", 1.0}, Range{1e-12, 1e6}, "none",
                 "stop pouring at this mass");
        t.number("target_height", &F::targetHeight, kMetre, Range{1e-4, kMaxPotHeight}, "none",
                 "stop pouring when the bed reaches this height (below zone_bottom)");
        t.number("follow_gap", &F::followGap, kMetre, Range{0.0, kMaxPotHeight}, 0.0,
                 "> 0: the zone rides this far above the bed top (at most zone_bottom); 0: a fixed zone");
        return t;
    }();
    return t;
}

// `x` in [lo, hi] (m), or refused naming the field and the bounds the pot sets.
double within(double x, double lo, double hi, const char* key, const char* why)
{
    if (!(x >= lo && x <= hi))
        config::refuseField("", "pour", key, config::numberText(x),
                            fmt::format("[{}, {}] m ({})", config::numberText(lo), config::numberText(hi), why));
    return x;
}

} // namespace

void readPour(const RecipeRoot& root, Recipe& r)
{
    const double dmax = r.sampler()->maxDiameter(), dmin = r.sampler()->minDiameter();
    PourFields f;
    pourTable().applyDefaults(f);
    pourTable().read(root.pour, f, "");
    PourSpec& P = r.pour;
    P.material = static_cast<std::uint16_t>(r.particleMaterial);
    const double R = 0.5 * r.potDiameter, H = r.potHeight;
    P.zoneRadius = within(f.zoneRadius.value_or(R - 0.6 * dmax), 0.5 * dmax, R, "zone_radius",
                          "half the largest diameter to the pot's radius");
    P.zoneTop = within(f.zoneTop.value_or(H - 0.6 * dmax), dmax, H, "zone_top", "the largest diameter to the pot's height");
    P.zoneBottom = within(f.zoneBottom.value_or(std::max(0.0, H - 0.04)), 0.0, P.zoneTop - dmax, "zone_bottom",
                          "at most zone_top less the largest diameter");
    P.massRate = f.massRate;
    P.batchInterval = f.batchInterval;
    P.initialVelocity = Vec3(0, 0, f.initialVelocity);
    P.maxAttempts = f.maxAttempts;
    P.targetCount = f.targetCount.value_or(0);
    P.targetMass = f.targetMass.value_or(0.0);
    P.targetHeight = f.targetHeight ? within(*f.targetHeight, 1e-4, P.zoneBottom, "target_height", "below zone_bottom") : 0.0;
    P.followGap = within(f.followGap, 0.0, P.zoneBottom, "follow_gap", "at most zone_bottom");
    if (P.followGap > 0 && std::abs(P.initialVelocity.z()) < 0.7)
        throw RecipeError(fmt::format("pour.initial_velocity = {:g}: with pour.follow_gap the particles must leave the "
                                      "zone at 0.7 m/s or faster (<= -0.7) so that none is taken for the bed top",
                                      P.initialVelocity.z()));
    if (P.targetCount == 0 && P.targetMass == 0 && P.targetHeight == 0)
        throw RecipeError("pour: give at least one of pour.target_count, pour.target_mass (kg), pour.target_height (m)");
    requireReachablePour(r, dmin);
}

std::vector<config::TableDoc> pourDocs() { return {{"[pour]", pourTable().docs()}}; }

} // namespace sinterbed::dem::recipe_detail
