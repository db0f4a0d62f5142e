#include "sinterbed/dem/pour/pour_settle.hpp"
#include "sinterbed/dem/moving_particles.hpp"
#include "sinterbed/dem/pour/progress_estimate.hpp"
#include "zone_placer.hpp"
#include "sinterbed/dem/shape/rounded_solid.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <vector>

namespace sinterbed::dem {

PourSettle::PourSettle(DemSystem& sys, PourSpec pour, SettleSpec settle, std::shared_ptr<const SizeSampler> sizes,
                       std::uint64_t seed)
    : sys_(sys), pour_(pour), settle_(settle), sizes_(std::move(sizes))
{
    state_.rng.seed(seed);
    state_.nextBatchStep = sys_.stepCount;
}

std::uint64_t PourSettle::stepsPerBatch() const
{
    return std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(pour_.batchInterval / sys_.dt)));
}

double PourSettle::bedHeight() const
{
    // At rest: slower than 0.5 m/s and at least 1 cm below the zone, where a particle
    // released from rest (initial_velocity = 0) already falls at 0.44 m/s; so a freshly
    // inserted particle is never taken for the bed. The top is the highest particle at
    // rest in the highest slab (one largest diameter thick) that the particles at rest
    // fill to at least 5 % of the zone's cross-section: a lone particle at the top of its
    // flight or sliding down the wall (a 10 mm granule fills 2 % of a 70 mm pot's slab)
    // is not a bed. Without this, one such granule at the target height stopped a pour
    // of a 70 mm pot at 38 mm of its 80.
    const auto& p = sys_.p;
    const double below = pour_.zoneBottom - 0.01;
    const double slab = sizes_->maxDiameter();
    const double slabVolume = M_PI * pour_.zoneRadius * pour_.zoneRadius * slab;
    std::vector<double> solid;
    std::vector<double> top;
    // a shaped granule's volume is its equal-volume sphere's (its radius is its bounding
    // ball's: a tetrahedron's is 1.7 times larger, 5 times the volume)
    const std::vector<double> radius = p.equalVolumeRadii();
    for (std::size_t i = 0; i < p.size(); ++i) {
        const double z = p.x[i].z();
        if (!(z < below && p.v[i].squaredNorm() < (z < below - 0.01 ? 0.25 : 0.04))) continue;
        const std::size_t k = static_cast<std::size_t>(std::max(0.0, z / slab));
        if (k >= solid.size()) {
            solid.resize(k + 1, 0.0);
            top.resize(k + 1, 0.0);
        }
        const double r = radius[i];
        solid[k] += 4.0 / 3.0 * M_PI * r * r * r;
        top[k] = std::max(top[k], z + r);
    }
    for (std::size_t k = solid.size(); k-- > 0;)
        if (solid[k] >= 0.05 * slabVolume) return top[k];
    return 0.0;
}

bool PourSettle::targetReached() const
{
    if (pour_.targetCount > 0 && sys_.p.size() >= pour_.targetCount) return true;
    if (pour_.targetMass > 0 && state_.massInserted >= pour_.targetMass) return true;
    if (pour_.targetHeight > 0 && bedHeight() >= pour_.targetHeight) return true;
    return false;
}

void PourSettle::insertBatch()
{
    state_.massOwed += pour_.massRate * stepsPerBatch() * sys_.dt;
    ++state_.batches;
    const auto& p = sys_.p;
    // a shaped granule is placed clear by its bounding ball, and turned at random
    const RoundedSolid* solid = sys_.shape->solid(pour_.material);
    const double placeFactor = solid ? 2.0 * solid->boundingRadius : 1.0;
    // the overlap grid's cells hold the largest bounding ball
    const double dmax = placeFactor * sizes_->maxDiameter();
    double zoneBottom = pour_.zoneBottom, zoneTop = pour_.zoneTop;
    if (pour_.followGap > 0) {
        const double lower = std::max(0.0, zoneBottom - (bedHeight() + pour_.followGap));
        zoneBottom -= lower;
        zoneTop -= lower;
    }
    // Particles already in or near the zone block insertion (overlap check).
    ZonePlacer placer(pour_, dmax, zoneBottom, zoneTop);
    for (std::size_t i = 0; i < p.size(); ++i)
        if (p.x[i].z() + p.radius[i] > zoneBottom - dmax) placer.occupy(p.x[i], p.radius[i]);
    const double volumeFactor = sys_.shape->volume(1.0);
    const double density = sys_.materials[pour_.material].density;
    while (true) {
        if (pour_.targetCount > 0 && p.size() >= pour_.targetCount) break;
        if (pour_.targetMass > 0 && state_.massInserted >= pour_.targetMass) break;
        // Draw on a copy; it becomes the state only once this particle is
        // placed or given up, so the batch stops cleanly on "mass not owed".
        Rng trial = state_.rng;
        const double d = sizes_->sampleDiameter(trial);
        const double r = 0.5 * d;
        const double m = density * volumeFactor * r * r * r;
        if (m > state_.massOwed * (1 + 1e-9)) break;
        Vec3 x;
        if (!placer.place(placeFactor * r, trial, x)) {
            // The zone is full: this particle and the rest wait for the next batch. The
            // generator is not advanced, so the next batch draws this same diameter again:
            // a coarse particle that did not fit is delayed, never dropped (dropping them
            // left the coarsest class 3 % short in mass on the base-case blend).
            ++state_.failedPlacements;
            break;
        }
        Eigen::Quaterniond turn = Eigen::Quaterniond::Identity();
        if (solid) {
            // uniform over rotations (Shoemake 1992): three uniforms, drawn after the placement
            std::uniform_real_distribution<double> u(0.0, 1.0);
            const double u1 = u(trial), a = 2.0 * M_PI * u(trial), b = 2.0 * M_PI * u(trial);
            const double s1 = std::sqrt(1.0 - u1), s2 = std::sqrt(u1);
            turn = Eigen::Quaterniond(s2 * std::cos(b), s1 * std::sin(a), s1 * std::cos(a), s2 * std::sin(b));
        }
        state_.rng = trial;
        sys_.addParticle(pour_.material, r, x, pour_.initialVelocity);
        if (solid) sys_.p.orientation.back() = turn;
        state_.massOwed -= m;
        state_.massInserted += m;
    }
    state_.nextBatchStep += stepsPerBatch();
}

bool PourSettle::settled() const
{
    const double elapsed = (sys_.stepCount - state_.phaseStartStep) * sys_.dt;
    if (elapsed + 0.5 * sys_.dt < settle_.minTime) return false;
    if (elapsed + 0.5 * sys_.dt >= settle_.maxTime) return true;
    return settleCriteriaMet();
}

bool PourSettle::settleCriteriaMet() const
{
    const std::size_t n = std::max<std::size_t>(1, sys_.p.size());
    if (!(sys_.kineticEnergy() / n < settle_.kineticEnergyPerParticle)) return false;
    if (sys_.maxSpeed() < settle_.maxSpeed) return true;
    return settle_.fastMassFraction > 0 &&
           movingParticles(sys_.p, settle_.maxSpeed).massFraction <= settle_.fastMassFraction;
}

std::uint64_t PourSettle::stepsToNextEvent(std::uint64_t untilStep, std::uint64_t minSteps,
                                           std::uint64_t checkSteps) const
{
    // The steps after which run()'s loop acts (a batch, the end of draining, a settle
    // check, a progress report or a look at the stop flag, untilStep); the steps in
    // between would pass through it doing nothing, so they run in one sys_.run call.
    const std::uint64_t s = sys_.stepCount;
    std::uint64_t k = 64 - (s & 63); // progress reports and the stop flag
    k = std::min(k, untilStep - s);  // untilStep > s here
    if (state_.phase == PourPhase::Pouring || state_.phase == PourPhase::Draining)
        k = std::min<std::uint64_t>(k, state_.nextBatchStep > s ? state_.nextBatchStep - s : 1);
    if (state_.phase == PourPhase::Settling) {
        const std::uint64_t e = s - state_.phaseStartStep;
        const std::uint64_t toCheck = e < minSteps ? minSteps - e : checkSteps - e % checkSteps;
        k = std::min(k, toCheck);
    }
    return std::max<std::uint64_t>(1, k);
}

bool PourSettle::run(const std::atomic<bool>* stop, const std::function<void(const Progress&)>& progress,
                     double progressEverySeconds, std::uint64_t untilStep)
{
    using clock = std::chrono::steady_clock;
    auto lastReport = clock::now();
    const std::uint64_t checkSteps =
        std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(settle_.checkInterval / sys_.dt)));
    const std::uint64_t minSteps = static_cast<std::uint64_t>(std::llround(settle_.minTime / sys_.dt));
    while (state_.phase != PourPhase::Done) {
        if ((stop && stop->load()) || sys_.stepCount >= untilStep) return false;
        if (state_.phase == PourPhase::Pouring && sys_.stepCount >= state_.nextBatchStep) {
            insertBatch();
            if (targetReached()) state_.phase = PourPhase::Draining;
        }
        sys_.run(stepsToNextEvent(untilStep, minSteps, checkSteps));
        if (state_.phase == PourPhase::Draining && sys_.stepCount >= state_.nextBatchStep) {
            state_.phase = PourPhase::Settling;
            state_.phaseStartStep = sys_.stepCount;
        }
        if (state_.phase == PourPhase::Settling) {
            const std::uint64_t e = sys_.stepCount - state_.phaseStartStep;
            if ((e >= minSteps && e % checkSteps == 0) || e == minSteps)
                if (settled()) state_.phase = PourPhase::Done;
        }
        if (progress && (sys_.stepCount & 63) == 0) {
            const auto now = clock::now();
            if (std::chrono::duration<double>(now - lastReport).count() >= progressEverySeconds) {
                lastReport = now;
                double poured = 0, settled = 0;
                if (state_.phase == PourPhase::Pouring) {
                    if (pour_.targetCount) poured = double(sys_.p.size()) / pour_.targetCount;
                    else if (pour_.targetMass > 0) poured = state_.massInserted / pour_.targetMass;
                    else if (pour_.targetHeight > 0) poured = bedHeight() / pour_.targetHeight;
                } else if (state_.phase == PourPhase::Settling) {
                    settled = (sys_.stepCount - state_.phaseStartStep) * sys_.dt / std::max(settle_.minTime, 1e-9);
                }
                progress(Progress{sys_, state_, bedHeight(), sys_.kineticEnergy(),
                                  pourProgress(state_.phase, poured, settled)});
            }
        }
    }
    return true;
}

} // namespace sinterbed::dem
