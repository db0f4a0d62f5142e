// The pour's progress as a fraction of its work, and the time left from it.
// Each step costs in proportion to the particles in the pot, and during the
// pour they grow in proportion to the time poured, so by the time a share q of
// the pour is in, q^2 of the pour's work is done: a progress bar linear in q
// runs ahead and its ETA falls short (at half the pour, under half of the
// time left: test_progress_estimate.cpp).
#pragma once
#include "sinterbed/dem/pour/pour_settle.hpp"

#include <algorithm>

namespace sinterbed::dem {

/// 0..1: pouring 0..0.5 (the poured share q, by count, mass or height, as q^2),
/// draining 0.5, settling 0.5..1 (linear in the settling time to min_time: the
/// particle count is then fixed).
inline double pourProgress(PourPhase phase, double pouredShare, double settledShare)
{
    const double q = std::clamp(pouredShare, 0.0, 1.0);
    switch (phase) {
    case PourPhase::Pouring: return 0.5 * q * q;
    case PourPhase::Draining: return 0.5;
    case PourPhase::Settling: return 0.5 + 0.5 * std::clamp(settledShare, 0.0, 1.0);
    case PourPhase::Done: return 1.0;
    }
    return 0.0;
}

/// Time left from the progress made since this process started (a run resumed from a
/// checkpoint starts part-way: its wall time so far belongs to its own share only).
class EtaEstimate {
public:
    /// fraction 0..1 now, wall seconds since this process started; < 0 while unknown.
    double secondsLeft(double fraction, double elapsed)
    {
        if (first_ < 0) {
            first_ = fraction;
            firstElapsed_ = elapsed;
        }
        const double done = fraction - first_, spent = elapsed - firstElapsed_;
        if (done < 1e-4 || spent <= 0) return -1;
        return spent * (1.0 - fraction) / done;
    }

private:
    double first_ = -1, firstElapsed_ = 0;
};

} // namespace sinterbed::dem
