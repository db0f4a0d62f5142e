// The fused force loops (DemSystem::forceChunkHertzHistory for hertz + history,
// DemSystem::forceChunkFamily for the contact family: linear-size or hertz with
// rolling resistance and adhesion)
// are optimisations only: from the same state it must give the forces, torques
// and spring histories of the generic law-by-law path (ContactBatch + virtual
// laws), whose physics the other tests check against theory, to rounding (it
// shares the sphere's two cross products, so the last bits differ), and it
// must not depend on the thread count (bit for bit).
#include "dem_test_support.hpp"
#include "sinterbed/dem/pour/pour_settle.hpp"
#include "sinterbed/dem/recipe.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <string>

using namespace sinterbed::dem;

namespace {

const std::string kRecipe = sinterbed::dem::testing::smallGlassPour(11);

struct PourRun : sinterbed::dem::testing::RecipePour {
    PourRun(bool fused, std::size_t parallelMin, const std::string& text = kRecipe)
        : RecipePour(text, parallelMin, fused)
    {
    }
};

// The sinter granules' laws on the same pour: linear-size + history, with and without
// constant-torque rolling and force-fraction adhesion (which reaches across a gap).
const std::string kLinearSizeRecipe = sinterbed::dem::testing::smallGlassPour(
    11, "normal = \"linear-size\"\nrolling = \"constant-torque\"\nrolling_friction = 0.15\n"
        "adhesion = \"force-fraction\"\nadhesion_params = { force_fraction = 0.5, distance = 0.0002 }\n");
const std::string kLinearSizePlainRecipe = sinterbed::dem::testing::smallGlassPour(11, "normal = \"linear-size\"\n");
// Hertz with rolling resistance (elastic-plastic: its own spring history) or with
// constant-torque rolling and adhesion.
const std::string kHertzRollingRecipe = sinterbed::dem::testing::smallGlassPour(
    11, "rolling = \"elastic-plastic\"\nrolling_friction = 0.15\n");
const std::string kHertzAdhesiveRecipe = sinterbed::dem::testing::smallGlassPour(
    11, "rolling = \"constant-torque\"\nrolling_friction = 0.15\n"
        "adhesion = \"force-fraction\"\nadhesion_params = { force_fraction = 0.5, distance = 0.0002 }\n");
const std::string kLinearSizeEpsdRecipe = sinterbed::dem::testing::smallGlassPour(
    11, "normal = \"linear-size\"\nrolling = \"elastic-plastic\"\nrolling_friction = 0.15\n");
// The plastic granules: linear-hysteretic (its deepest overlap kept ahead of the
// tangential spring in the history record) with the granules' rolling and adhesion,
// and with elastic-plastic rolling (whose spring then sits one place further on).
const std::string kHystereticRecipe = sinterbed::dem::testing::smallGlassPour(
    11, "normal = \"linear-hysteretic\"\nrolling = \"constant-torque\"\nrolling_friction = 0.15\n"
        "adhesion = \"force-fraction\"\nadhesion_params = { force_fraction = 0.5, distance = 0.0002 }\n");
const std::string kHystereticEpsdRecipe = sinterbed::dem::testing::smallGlassPour(
    11, "normal = \"linear-hysteretic\"\nrolling = \"elastic-plastic\"\nrolling_friction = 0.15\n");
// steps until a bed has formed (pair and wall contacts): the softer law has a shorter time step
std::uint64_t bedSteps(const std::string& text)
{
    return text == kRecipe || text == kHertzRollingRecipe ? 3000 : 15000;
}

// the trajectory and every contact's spring history
std::vector<double> state(const DemSystem& s)
{
    std::vector<double> out = sinterbed::dem::testing::trajectoryState(s);
    out.insert(out.end(), s.nl.history.begin(), s.nl.history.end());
    out.insert(out.end(), s.wallHistory.begin(), s.wallHistory.end());
    return out;
}

} // namespace

// Largest difference between two arrays of vectors, over the largest magnitude in the first.
double relativeGap(const std::vector<Vec3>& a, const std::vector<Vec3>& b)
{
    double gap = 0, scale = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        gap = std::max(gap, (a[i] - b[i]).norm());
        scale = std::max(scale, a[i].norm());
    }
    return gap / scale;
}

double relativeGap(const std::vector<double>& a, const std::vector<double>& b)
{
    double gap = 0, scale = 0;
    for (std::size_t i = 0; i < a.size(); ++i) {
        gap = std::max(gap, std::abs(a[i] - b[i]));
        scale = std::max(scale, std::abs(a[i]));
    }
    return gap / scale;
}

// One force pass from the same state by two paths: forces, torques and spring
// histories (pairs and walls) the same to rounding, contact flags exactly.
void expectSameForcePass(const DemSystem& a, const DemSystem& b)
{
    EXPECT_LT(relativeGap(a.p.f, b.p.f), 1e-12);
    EXPECT_LT(relativeGap(a.p.t, b.p.t), 1e-12);
    EXPECT_LT(relativeGap(a.nl.history, b.nl.history), 1e-12);
    EXPECT_EQ(a.nl.active, b.nl.active);
    EXPECT_LT(relativeGap(a.wallHistory, b.wallHistory), 1e-12);
    EXPECT_EQ(a.wallActive, b.wallActive);
    EXPECT_DOUBLE_EQ(b.lastMaxOverlapRatio(), a.lastMaxOverlapRatio());
}

// Two identical generic pours (the generic path is deterministic), then one
// force pass from that same state by each path.
void expectFusedPassMatchesGeneric(const std::string& text, const std::string& loop)
{
    PourRun generic(false, 2000, text), fused(false, 2000, text);
    // until a bed has formed (a softer law has a shorter time step)
    for (std::uint64_t stop = 3000; stop <= 60000 && generic.sys.contactStats().pairContacts <= 50; stop += 3000) {
        generic.pour->run(nullptr, {}, 0.5, stop);
        fused.pour->run(nullptr, {}, 0.5, stop);
    }
    ASSERT_EQ(state(fused.sys), state(generic.sys));
    ASSERT_GT(fused.sys.p.size(), 100u);
    const ContactStats c = fused.sys.contactStats();
    ASSERT_GT(c.pairContacts, 50u); // a bed has formed: pair and wall contacts are exercised
    ASSERT_GT(c.wallContacts, 10u);
    EXPECT_EQ(fused.sys.forceLoop(), "generic");
    fused.sys.fusedKernel = true;
    EXPECT_EQ(fused.sys.forceLoop(), loop);
    generic.sys.computeForces();
    fused.sys.computeForces();
    expectSameForcePass(generic.sys, fused.sys);
}

TEST(FusedKernel, SameForcesAsTheGenericLawPathToRounding)
{
    expectFusedPassMatchesGeneric(kRecipe, "fused hertz-history");
}

TEST(FusedKernel, ContactFamilySameForcesAsTheGenericLawPath)
{
    expectFusedPassMatchesGeneric(kLinearSizeRecipe, "fused linear-size family");
    expectFusedPassMatchesGeneric(kLinearSizePlainRecipe, "fused linear-size family");
    expectFusedPassMatchesGeneric(kLinearSizeEpsdRecipe, "fused linear-size family");
    expectFusedPassMatchesGeneric(kHertzRollingRecipe, "fused hertz family");
    expectFusedPassMatchesGeneric(kHertzAdhesiveRecipe, "fused hertz family");
    expectFusedPassMatchesGeneric(kHystereticRecipe, "fused linear-hysteretic family");
    expectFusedPassMatchesGeneric(kHystereticEpsdRecipe, "fused linear-hysteretic family");
}

// A law outside both families (here the linear spring of Hertz-overlap stiffness) keeps
// the generic path.
TEST(FusedKernel, OtherLawsKeepTheGenericPath)
{
    PourRun other(true, 2000, sinterbed::dem::testing::smallGlassPour(11, "normal = \"linear\"\n"));
    other.pour->run(nullptr, {}, 0.5, 10);
    EXPECT_EQ(other.sys.forceLoop(), "generic");
}

// A monodisperse bed (one radius, mass and material) runs the fused loop with R*,
// m* and the coefficients as constants: from the same state it must give the
// per-pair path's forces, torques and spring histories (to rounding: the two
// instantiations may contract products into FMAs differently), and a
// polydisperse bed must not be taken for a uniform one.
TEST(FusedKernel, UniformBedGivesThePerPairPathsForces)
{
    std::string text = kRecipe;
    const std::size_t a = text.find("sieve = ["), b = text.find("[pour]");
    text.replace(a, b - a, "diameter = 0.003\n");
    sinterbed::dem::testing::RecipePour uniform(text), perPair(text);
    uniform.pour->run(nullptr, {}, 0.5, 3000);
    perPair.pour->run(nullptr, {}, 0.5, 3000);
    ASSERT_EQ(state(uniform.sys), state(perPair.sys)); // both ran the uniform path
    ASSERT_TRUE(uniform.sys.uniformBed());
    const ContactStats c = uniform.sys.contactStats();
    ASSERT_GT(c.pairContacts, 50u);
    ASSERT_GT(c.wallContacts, 10u);
    perPair.sys.uniformFastPath = false;
    uniform.sys.computeForces();
    perPair.sys.computeForces();
    expectSameForcePass(perPair.sys, uniform.sys);

    PourRun poly(true, 2000);
    poly.pour->run(nullptr, {}, 0.1, 3000);
    EXPECT_GT(poly.sys.p.size(), 10u);
    EXPECT_FALSE(poly.sys.uniformBed());
}

// A whole pour on the fused path ends in the same bed as on the generic one:
// trajectories part at rounding level, the bed's statistics do not.
TEST(FusedKernel, SamePouredBedAsTheGenericLawPath)
{
    PourRun generic(false, 2000), fused(true, 2000);
    generic.pour->run(nullptr, {}, 0.5, 3000);
    fused.pour->run(nullptr, {}, 0.5, 3000);
    ASSERT_EQ(fused.sys.p.size(), generic.sys.p.size());
    const ContactStats a = generic.sys.contactStats(), b = fused.sys.contactStats();
    EXPECT_NEAR(b.coordination, a.coordination, 0.01 * a.coordination);
    EXPECT_NEAR(b.meanOverlap, a.meanOverlap, 0.01 * a.meanOverlap);
}

TEST(FusedKernel, SameResultOnOneAndTwoThreads)
{
    for (const std::string& text : {kRecipe, kLinearSizeRecipe, kHertzRollingRecipe}) {
        const int saved = omp_get_max_threads();
        omp_set_num_threads(1);
        PourRun one(true, 0, text);
        one.pour->run(nullptr, {}, 0.5, bedSteps(text));
        omp_set_num_threads(2);
        PourRun two(true, 0, text);
        two.pour->run(nullptr, {}, 0.5, bedSteps(text));
        omp_set_num_threads(saved);
        ASSERT_GT(one.sys.contactStats().pairContacts, 50u);
        EXPECT_EQ(state(one.sys), state(two.sys));
    }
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
