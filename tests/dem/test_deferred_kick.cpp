// DemSystem::run defers each step's closing half kick into the next step's
// kick-drift pass, and PourSettle::run hands it the steps between two of its
// events in one call. Both are reorderings of the same arithmetic: the state
// they reach must be that of stepping one step at a time, bit for bit.
#include "dem_test_support.hpp"
#include "sinterbed/dem/pour/pour_settle.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

using namespace sinterbed::dem;

namespace {

// Polydisperse beads raining into a small cylinder, then settling with the
// kinetic-energy test every 5 ms: every phase of the pour within 0.06 s.
const char* kRecipe = R"(
seed = 5
[[materials]]
name = "glass"
density = 2500
youngs_modulus = 1e7
poisson_ratio = 0.25
[[interactions]]
materials = ["glass", "glass"]
restitution = 0.77
friction = 0.39
[pot]
diameter = 0.025
height = 0.05
[particles]
material = "glass"
sieve = [ { lower = 0.002, upper = 0.003, mass_fraction = 0.5 },
          { lower = 0.003, upper = 0.004, mass_fraction = 0.5 } ]
[pour]
zone_bottom = 0.025
mass_rate = 0.5
batch_interval = 0.004
target_count = 150
[settle]
min_time = 0.02
max_time = 0.06
check_interval = 0.005
kinetic_energy_per_particle = 1e-7
max_speed = 0.05
)";

using sinterbed::dem::testing::RecipePour;

// trajectory, forces and torques, the pour's clock and its phase
std::vector<double> fullState(const RecipePour& r)
{
    std::vector<double> out = sinterbed::dem::testing::trajectoryState(r.sys);
    for (std::size_t i = 0; i < r.sys.p.size(); ++i)
        for (int k = 0; k < 3; ++k) out.insert(out.end(), {r.sys.p.f[i][k], r.sys.p.t[i][k]});
    const PourState& s = r.pour->state();
    out.insert(out.end(), {r.sys.time, double(r.sys.stepCount), double(int(s.phase)), double(s.phaseStartStep),
                           double(s.nextBatchStep), s.massInserted});
    return out;
}

} // namespace

TEST(DeferredKick, PourInOneGoEqualsThePourStepByStep)
{
    RecipePour whole(kRecipe);
    ASSERT_TRUE(whole.pour->run());
    // untilStep one past the clock: every call runs one step and returns, i.e. each
    // step's closing kick runs at its end and the loop looks at every step.
    RecipePour stepped(kRecipe);
    std::uint64_t calls = 0;
    while (!stepped.pour->run(nullptr, {}, 0.5, stepped.sys.stepCount + 1)) ASSERT_LT(++calls, 100000u);
    EXPECT_EQ(whole.sys.p.size(), 150u);
    EXPECT_EQ(stepped.pour->state().phase, PourPhase::Done);
    // the pour went through its phases: a settle that ended on its criteria or at max_time
    EXPECT_GE(whole.sys.stepCount * whole.sys.dt, 0.02 + 0.004);
    EXPECT_EQ(fullState(whole), fullState(stepped));
}

TEST(DeferredKick, RunEqualsRepeatedStepsOnTwoThreads)
{
    const int saved = omp_get_max_threads();
    omp_set_num_threads(2);
    // a bed in motion (the pour half done), then the same 317 steps two ways; the blow-up
    // check every 50 steps falls inside them and needs the kicked velocities.
    RecipePour a(kRecipe, 0), b(kRecipe, 0);
    a.pour->run(nullptr, {}, 0.5, 1500);
    b.pour->run(nullptr, {}, 0.5, 1500);
    ASSERT_EQ(fullState(a), fullState(b));
    ASSERT_GT(a.sys.p.size(), 50u);
    ASSERT_EQ(a.sys.checkInterval, 50);
    const std::uint64_t rebuilds = a.sys.rebuilds;
    a.sys.run(317);
    for (int k = 0; k < 317; ++k) b.sys.step();
    omp_set_num_threads(saved);
    EXPECT_GT(a.sys.rebuilds, rebuilds); // the lists were rebuilt within the run
    EXPECT_EQ(fullState(a), fullState(b));
}
