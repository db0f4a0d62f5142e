// The pack's progress bar and ETA (progress_estimate.hpp) against a pour whose
// cost is known: each step costs in proportion to the particles in the pot,
// which grow linearly while pouring and then stay. With the settling time
// chosen so that the settle costs what the pour does (the bar's 50/50 split),
// the remaining wall time is known in closed form at every moment.
#include "sinterbed/dem/pour/progress_estimate.hpp"

#include <gtest/gtest.h>

using namespace sinterbed::dem;

namespace {
// Pour of T simulated seconds; wall time k t^2 by pour time t (cost c N(t) per simulated
// second with N growing linearly: dW/dt = 2 k t), then a settle of T / 2 at the full
// count (dW/ds = 2 k T), which costs k T^2 as well.
constexpr double kT = 2.0, kK = 300.0;
double wallAtPour(double t) { return kK * t * t; }
double wallAtSettle(double s) { return kK * kT * kT + 2 * kK * kT * s; }
constexpr double kTotal = 2 * kK * kT * kT;
} // namespace

TEST(ProgressEstimate, EtaOfAPourWhoseCostGrowsWithTheBedIsTheTimeLeft)
{
    EtaEstimate eta;
    EXPECT_LT(eta.secondsLeft(pourProgress(PourPhase::Pouring, 0.0, 0.0), 0.0), 0.0); // nothing done yet: unknown
    for (double q : {0.1, 0.3, 0.5, 0.9}) {
        const double t = q * kT;
        const double left = eta.secondsLeft(pourProgress(PourPhase::Pouring, q, 0.0), wallAtPour(t));
        EXPECT_NEAR(left, kTotal - wallAtPour(t), 1e-9 * kTotal) << "poured share " << q;
    }
    EXPECT_NEAR(eta.secondsLeft(pourProgress(PourPhase::Draining, 1.0, 0.0), wallAtPour(kT)), kTotal / 2,
                1e-9 * kTotal);
    for (double share : {0.2, 0.6, 1.0}) {
        const double s = share * kT / 2;
        const double left = eta.secondsLeft(pourProgress(PourPhase::Settling, 1.0, share), wallAtSettle(s));
        EXPECT_NEAR(left, kTotal - wallAtSettle(s), 1e-9 * kTotal) << "settled share " << share;
    }
    // A bar linear in the poured share (what it was) gives at half the pour 900 s left
    // against the true 2,100 s: under half.
    const double linear = 0.5 * 0.5, spent = wallAtPour(0.5 * kT);
    EXPECT_LT(spent * (1 - linear) / linear, 0.5 * (kTotal - spent));
}

TEST(ProgressEstimate, ResumedRunCountsOnlyTheProgressItMadeItself)
{
    // Resumed at 30 %: after 100 s it is at 40 %, so 60 % are left at 10 % per 100 s.
    EtaEstimate eta;
    EXPECT_LT(eta.secondsLeft(0.3, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(eta.secondsLeft(0.4, 100.0), 600.0);
    // a bed height that dips below where the run started: no estimate rather than a wrong one
    EtaEstimate dipping;
    dipping.secondsLeft(0.3, 0.0);
    EXPECT_LT(dipping.secondsLeft(0.29, 50.0), 0.0);
}

TEST(ProgressEstimate, FractionStaysWithinItsPhase)
{
    EXPECT_DOUBLE_EQ(pourProgress(PourPhase::Pouring, 0.0, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(pourProgress(PourPhase::Pouring, 1.3, 0.0), 0.5); // overshoot of the target height
    EXPECT_DOUBLE_EQ(pourProgress(PourPhase::Pouring, -0.1, 0.0), 0.0);
    EXPECT_DOUBLE_EQ(pourProgress(PourPhase::Settling, 1.0, 2.0), 1.0); // settling past min_time
    EXPECT_DOUBLE_EQ(pourProgress(PourPhase::Done, 1.0, 1.0), 1.0);
}
