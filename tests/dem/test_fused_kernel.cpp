// The fused hertz + history force loop (DemSystem::forceChunkHertzHistory) is
// an optimisation only: a pour with it must follow exactly the trajectory of
// the generic law-by-law path (ContactBatch + virtual laws), whose physics the
// other tests check against theory, and must not depend on the thread count.
#include "dem_test_support.hpp"
#include "sinterbed/dem/pour/pour_settle.hpp"
#include "sinterbed/dem/recipe.hpp"

#include <gtest/gtest.h>
#include <omp.h>

using namespace sinterbed::dem;

namespace {

// Polydisperse beads (2-4 mm) raining into a 30 mm cylinder: pair, bottom
// and side-wall contacts, sliding and sticking, list rebuilds and re-sorts.
const char* kRecipe = R"(
seed = 11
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

struct PourRun : sinterbed::dem::testing::RecipePour {
    PourRun(bool fused, std::size_t parallelMin) : RecipePour(kRecipe, parallelMin, fused) {}
};

// the trajectory and every contact's spring history
std::vector<double> state(const DemSystem& s)
{
    std::vector<double> out = sinterbed::dem::testing::trajectoryState(s);
    out.insert(out.end(), s.nl.history.begin(), s.nl.history.end());
    out.insert(out.end(), s.wallHistory.begin(), s.wallHistory.end());
    return out;
}

} // namespace

TEST(FusedKernel, SameTrajectoryAsTheGenericLawPath)
{
    PourRun generic(false, 2000), fused(true, 2000);
    generic.pour->run(nullptr, {}, 0.5, 3000);
    fused.pour->run(nullptr, {}, 0.5, 3000);
    ASSERT_GT(fused.sys.p.size(), 100u);
    ASSERT_GT(fused.sys.contactStats().pairContacts, 50u); // a bed has formed: contacts were exercised
    EXPECT_EQ(state(fused.sys), state(generic.sys));       // bit-identical
    // the fused loop divides only for a candidate maximum: equal to within rounding
    EXPECT_DOUBLE_EQ(fused.sys.lastMaxOverlapRatio(), generic.sys.lastMaxOverlapRatio());
}

TEST(FusedKernel, SameResultOnOneAndTwoThreads)
{
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    PourRun one(true, 0);
    one.pour->run(nullptr, {}, 0.5, 3000);
    omp_set_num_threads(2);
    PourRun two(true, 0);
    two.pour->run(nullptr, {}, 0.5, 3000);
    omp_set_num_threads(saved);
    EXPECT_EQ(state(one.sys), state(two.sys));
}

// The owner-computes split (one run of blocks per thread) is planned for the
// threads asked for; when the runtime grants fewer (here: the pour runs inside
// an active parallel region, so its own regions get one thread while
// omp_get_max_threads() still says 2), no block may be left out.
TEST(FusedKernel, FewerThreadsThanPlannedStillComputesEveryBlock)
{
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    PourRun one(true, 0);
    one.pour->run(nullptr, {}, 0.5, 3000);
    omp_set_num_threads(2);
    PourRun granted(true, 0);
    int inner = 0;
#pragma omp parallel num_threads(2)
    {
#pragma omp single
        {
#pragma omp parallel
            inner = omp_get_num_threads();
            granted.pour->run(nullptr, {}, 0.5, 3000);
        }
    }
    omp_set_num_threads(saved);
    ASSERT_EQ(inner, 1) << "the nested region was meant to get fewer threads than omp_get_max_threads()";
    EXPECT_EQ(state(one.sys), state(granted.sys));
}
