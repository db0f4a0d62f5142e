// [pour]: the insertion zone, the mass rate and the targets that end the pour.
#include "recipe_readers.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <cmath>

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

} // namespace

void readPour(Section& top, Recipe& r)
{
    const double dmax = r.sampler()->maxDiameter(), dmin = r.sampler()->minDiameter();
    Section pour = top.sub("pour", true);
    PourSpec& P = r.pour;
    P.material = static_cast<std::uint16_t>(r.particleMaterial);
    const double R = 0.5 * r.potDiameter;
    P.zoneRadius = pour.number("zone_radius", 0.5 * dmax, R, R - 0.6 * dmax, "m");
    P.zoneTop = pour.number("zone_top", dmax, r.potHeight, r.potHeight - 0.6 * dmax, "m");
    P.zoneBottom = pour.number("zone_bottom", 0.0, P.zoneTop - dmax, std::max(0.0, r.potHeight - 0.04), "m (<= zone_top - largest diameter)");
    P.massRate = pour.number("mass_rate", 1e-12, 1e6, std::nullopt, "kg/s");
    P.batchInterval = pour.number("batch_interval", 1e-6, 100.0, 0.035, "s");
    P.initialVelocity = Vec3(0, 0, pour.number("initial_velocity", -100.0, 0.0, -1.0, "m/s (vertical, <= 0)"));
    P.maxAttempts = static_cast<int>(pour.integer("max_attempts", 1, 1000000, 200));
    P.targetCount = pour.integer("target_count", 1, 100000000, 0);
    P.targetMass = pour.number("target_mass", 1e-12, 1e6, 0.0, "kg");
    P.targetHeight = pour.number("target_height", 1e-4, P.zoneBottom, 0.0, "m (below zone_bottom)");
    P.followGap = pour.number("follow_gap", 0.0, P.zoneBottom, 0.0, "m (0 = fixed zone)");
    if (P.followGap > 0 && std::abs(P.initialVelocity.z()) < 0.7)
        throw RecipeError(fmt::format("pour.initial_velocity = {:g}: with pour.follow_gap the particles must leave the "
                                      "zone at 0.7 m/s or faster (<= -0.7) so that none is taken for the bed top",
                                      P.initialVelocity.z()));
    if (P.targetCount == 0 && P.targetMass == 0 && P.targetHeight == 0)
        throw RecipeError("pour: give at least one of pour.target_count, pour.target_mass (kg), pour.target_height (m)");
    pour.finish();
    requireReachablePour(r, dmin);
}

} // namespace sinterbed::dem::recipe_detail
