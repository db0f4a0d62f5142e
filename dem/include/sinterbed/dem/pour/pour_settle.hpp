// Filling and settling: particles rain in batches from a cylindrical zone
// above the bed at a set mass rate until a target count, mass or bed height,
// then the bed settles until kinetic energy and speed fall below thresholds.
// The protocol follows the LIGGGHTS peer benchmark (insert/rate/region).
#pragma once
#include "sinterbed/dem/size_sampler.hpp"
#include "sinterbed/dem/system.hpp"

#include <atomic>
#include <functional>
#include <memory>

namespace sinterbed::dem {

struct PourSpec {
    std::uint16_t material = 0;
    double zoneCentreX = 0, zoneCentreY = 0;
    double zoneRadius = 0.03;   ///< particles lie wholly inside this radius
    double zoneBottom = 0.16, zoneTop = 0.2;
    double massRate = 0.1;      ///< kg/s
    double batchInterval = 0.035; ///< s between batches
    Vec3 initialVelocity{0, 0, -1};
    int maxAttempts = 200;      ///< random tries per particle before it waits for the next batch
    std::uint64_t targetCount = 0; ///< 0 = unused
    double targetMass = 0;      ///< kg, 0 = unused
    double targetHeight = 0;    ///< m, 0 = unused
    /// > 0: the zone rides on the bed, its bottom this far (m) above the bed top
    /// (never above zoneBottom), so that soft particles land slowly, as a pot is
    /// charged gently by hand rather than dropped from the top of the column.
    double followGap = 0;
};

struct SettleSpec {
    double minTime = 0.0;       ///< s
    double maxTime = 2.0;       ///< s
    double kineticEnergyPerParticle = 1e-9; ///< J
    double maxSpeed = 1e-3;     ///< m/s
    /// The particles at or above maxSpeed may carry up to this share of the bed's mass
    /// (0: none may be that fast). Lets a full size distribution's bed end its settle
    /// while free fines still fall through its pores (dem/README.md, "Fines still falling").
    double fastMassFraction = 0.0;
    double checkInterval = 0.01; ///< s
};

enum class PourPhase : int { Pouring = 0, Draining = 1, Settling = 2, Done = 3 };

/// Everything the pour needs to resume exactly (stored in checkpoints).
struct PourState {
    PourPhase phase = PourPhase::Pouring;
    std::uint64_t nextBatchStep = 0;
    std::uint64_t phaseStartStep = 0;
    double massOwed = 0;        ///< kg scheduled but not yet inserted
    double massInserted = 0;
    std::uint64_t batches = 0;
    std::uint64_t failedPlacements = 0;
    Rng rng{1};
};

struct Progress {
    const DemSystem& sys;
    const PourState& state;
    double bedHeight;
    double kineticEnergy;
    double fractionDone; ///< 0..1 estimate
};

class PourSettle {
public:
    PourSettle(DemSystem& sys, PourSpec pour, SettleSpec settle, std::shared_ptr<const SizeSampler> sizes,
               std::uint64_t seed);

    /// Run until done (returns true), or until `stop` becomes true or the step
    /// count reaches `untilStep` (returns false). Pausing never changes the
    /// trajectory: a run in pieces is bit-identical to one in one piece.
    bool run(const std::atomic<bool>* stop = nullptr, const std::function<void(const Progress&)>& progress = {},
             double progressEverySeconds = 0.5, std::uint64_t untilStep = ~0ull);

    /// Highest particle top among particles that have come to rest below the zone.
    double bedHeight() const;
    PourState& state() { return state_; }
    const PourState& state() const { return state_; }
    std::uint64_t stepsPerBatch() const;
    /// Whether the settling thresholds hold now: kinetic energy per particle below its
    /// threshold, and the largest speed below max_speed, or the particles at or above it
    /// carrying at most fast_mass_fraction of the bed's mass. A settle that reaches max_time
    /// ends without them: the pack command then warns and marks the bed unsettled.
    bool settleCriteriaMet() const;

private:
    void insertBatch();
    bool targetReached() const;
    bool settled() const;
    /// How many steps run() may take in one go before its loop has something to do.
    std::uint64_t stepsToNextEvent(std::uint64_t untilStep, std::uint64_t minSteps, std::uint64_t checkSteps) const;

    DemSystem& sys_;
    PourSpec pour_;
    SettleSpec settle_;
    std::shared_ptr<const SizeSampler> sizes_;
    PourState state_;
};

} // namespace sinterbed::dem
