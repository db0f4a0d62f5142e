// Embedded fines (dem/src/embedding.cpp): a fine engulfed by a much larger
// granule joins it. Checked against the conservation laws written from their
// definitions (total mass, solid volume, centre of mass, linear momentum,
// angular momentum about a fixed point), against the capture criterion, and
// for the bookkeeping of the other contacts.
#include "dem_test_support.hpp"
#include "sinterbed/dem/io/bed_file.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <filesystem>

using namespace sinterbed::dem;
using namespace sinterbed::dem::testing;

namespace {

struct Totals {
    double mass = 0, volume = 0, liquid = 0;
    Vec3 momentum = Vec3::Zero(), centre = Vec3::Zero(), angular = Vec3::Zero();
};

Totals totals(const DemSystem& s)
{
    Totals t;
    for (std::size_t i = 0; i < s.p.size(); ++i) {
        const double m = s.p.mass[i], r = s.p.radius[i];
        t.mass += m;
        t.volume += 4.0 / 3.0 * M_PI * r * r * r;
        t.liquid += s.p.liquid[i];
        t.momentum += m * s.p.v[i];
        t.centre += m * s.p.x[i];
        // about the origin: orbital m x x v plus spin (2/5 m r^2) w of a solid sphere
        t.angular += m * s.p.x[i].cross(s.p.v[i]) + 0.4 * m * r * r * s.p.w[i];
    }
    t.centre /= t.mass;
    return t;
}

std::unique_ptr<DemSystem> hostAndFine(double rHost, double rFine, double overlapOfFineRadius)
{
    PairSetup ps;
    ps.E = 1e5;
    auto sys = makeSystem(ps, 0.01);
    sys->embedding.enabled = true;
    sys->skin = 0.2e-3;
    sys->dt = 1e-7;
    const double dist = rHost + rFine - overlapOfFineRadius * rFine;
    sys->addParticle(0, rHost, Vec3(0.01, -0.02, 0.03), Vec3(0.3, -0.1, 0.2));
    sys->addParticle(0, rFine, Vec3(0.01, -0.02, 0.03) + dist * Vec3(0.6, 0.0, 0.8), Vec3(-1.1, 0.7, 0.4));
    sys->p.w[0] = Vec3(5, -3, 2);
    sys->p.w[1] = Vec3(-40, 10, 25);
    sys->computeForces(); // builds the lists
    return sys;
}

} // namespace

TEST(Embedding, EngulfedFineJoinsItsHostConservingMassVolumeMomentumAndAngularMomentum)
{
    auto sys = hostAndFine(2e-3, 0.25e-3, 1.2);
    const Totals before = totals(*sys);
    ASSERT_EQ(sys->embedEngulfedFines(), 1u);
    ASSERT_EQ(sys->p.size(), 1u);
    const Totals after = totals(*sys);
    EXPECT_NEAR(after.mass, before.mass, 1e-15 * before.mass);
    EXPECT_NEAR(after.volume, before.volume, 1e-12 * before.volume);
    EXPECT_NEAR(after.liquid, before.liquid, 1e-12 * before.liquid);
    EXPECT_LT((after.momentum - before.momentum).norm(), 1e-12 * before.momentum.norm());
    EXPECT_LT((after.centre - before.centre).norm(), 1e-15);
    EXPECT_LT((after.angular - before.angular).norm(), 1e-10 * before.angular.norm());
    EXPECT_EQ(sys->embeddedCount, 1u);
    const double fineMass = 2500 * 4.0 / 3.0 * M_PI * std::pow(0.25e-3, 3);
    EXPECT_NEAR(sys->embeddedMass, fineMass, 1e-12 * fineMass);
}

TEST(Embedding, OnlyAFineWhoseCentreReachedTheHostsSurfaceAndOnlyMuchSmallerThanIt)
{
    EXPECT_EQ(hostAndFine(2e-3, 0.25e-3, 0.95)->embedEngulfedFines(), 0u); // overlap below one fine radius
    EXPECT_EQ(hostAndFine(2e-3, 0.25e-3, 1.05)->embedEngulfedFines(), 1u);
    EXPECT_EQ(hostAndFine(2e-3, 0.6e-3, 1.5)->embedEngulfedFines(), 0u);  // 3.3:1, below the 4:1 default
    auto sys = hostAndFine(2e-3, 0.6e-3, 1.5);
    sys->embedding.minSizeRatio = 3.0;
    EXPECT_EQ(sys->embedEngulfedFines(), 1u);
}

TEST(Embedding, OtherContactsKeepTheirSpringHistoryAndTheSystemRunsOn)
{
    // A host with a fine inside it, and a bead resting on the host whose
    // tangential spring is loaded by sliding; the merge must leave that spring.
    PairSetup ps;
    ps.E = 1e5;
    auto sys = makeSystem(ps);
    sys->embedding.enabled = true;
    sys->skin = 0.2e-3;
    sys->dt = 1e-7;
    const double R = 2e-3;
    sys->addParticle(0, R, Vec3::Zero());
    sys->addParticle(0, R, Vec3(2 * R - 1e-5, 0, 0), Vec3(0, 0.01, 0)); // touching, sliding in y
    sys->run(20);
    auto springOfPair = [&](const DemSystem& s) {
        for (std::size_t i = 0; i < s.nl.rows(); ++i)
            for (std::uint32_t q = s.nl.offset[i]; q < s.nl.offset[i + 1]; ++q)
                if (s.p.id[i] + s.p.id[s.nl.partner[q]] == 1) // the pair of particles 0 and 1
                    return Vec3(s.nl.history[q * s.historyStride()], s.nl.history[q * s.historyStride() + 1],
                                s.nl.history[q * s.historyStride() + 2]);
        return Vec3(Vec3::Constant(NAN));
    };
    sys->addParticle(0, 0.2e-3, Vec3(-R + 0.1e-3, 0, 0)); // engulfed: centre 0.1 mm inside the host
    sys->computeForces(); // a list with all three (the spring moves on by one step)
    const Vec3 spring = springOfPair(*sys);
    ASSERT_GT(spring.norm(), 0.0);
    ASSERT_EQ(sys->embedEngulfedFines(), 1u);
    EXPECT_EQ(sys->p.size(), 2u);
    EXPECT_EQ(springOfPair(*sys), spring);
    sys->run(20); // lists rebuilt around the grown host
    EXPECT_EQ(sys->p.size(), 2u);
    EXPECT_TRUE(sys->p.x[0].allFinite() && sys->p.x[1].allFinite());
}

namespace {

// Soft granules (E 1e5 Pa, Hertz) of 2.5-3.5 mm raining onto fines of 0.3-0.5 mm
// (2 % of the mass): a coarse granule landing at ~1 m/s presses a fine into
// the floor by ~1 mm, far past the fine's radius, so fines get embedded.
const char* kSoftRecipe = R"(
seed = 5
[[materials]]
name = "granule"
density = 2000
youngs_modulus = 1e5
poisson_ratio = 0.25
[[interactions]]
materials = ["granule", "granule"]
restitution = 0.3
friction = 0.5
[pot]
diameter = 0.03
height = 0.06
[particles]
material = "granule"
sieve = [ { lower = 0.0003, upper = 0.0005, mass_fraction = 0.02 },
          { lower = 0.0025, upper = 0.0035, mass_fraction = 0.98 } ]
[pour]
zone_bottom = 0.03
mass_rate = 0.3
batch_interval = 0.01
target_count = 600
[embedding]
enabled = true
[checks]
max_overlap_ratio = 5.0
max_speed = 50.0
)";

struct SoftPour : RecipePour {
    explicit SoftPour(std::size_t parallelMin = 2000) : RecipePour(kSoftRecipe, parallelMin) {}
};

std::vector<double> soft_state(const DemSystem& s)
{
    std::vector<double> out;
    for (std::size_t i = 0; i < s.p.size(); ++i) {
        out.insert(out.end(), {double(s.p.id[i]), s.p.radius[i], s.p.mass[i]});
        for (int k = 0; k < 3; ++k) out.insert(out.end(), {s.p.x[i][k], s.p.v[i][k], s.p.w[i][k]});
    }
    return out;
}

} // namespace

TEST(Embedding, APourWithEmbeddingRestartsOnTheSameTrajectoryAndDoesNotDependOnThreads)
{
    const std::uint64_t total = 5000, half = 2300;
    SoftPour a;
    a.pour->run(nullptr, {}, 0.5, total);
    ASSERT_GT(a.sys.embeddedCount, 0u) << "the case must exercise embedding";
    // every embedded fine's mass is still in the bed
    double mass = 0;
    for (double m : a.sys.p.mass) mass += m;
    EXPECT_NEAR(mass, a.pour->state().massInserted, 1e-9 * mass);

    SoftPour b;
    b.pour->run(nullptr, {}, 0.5, half);
    ASSERT_GT(b.sys.embeddedCount, 0u) << "and before the checkpoint";
    const std::string path = (std::filesystem::temp_directory_path() / "sinterbed_dem_embedding_restart.h5").string();
    writeCheckpoint(path, b.sys, b.pour->state(), RunMetadata{b.recipe.text});
    SoftPour c;
    readCheckpoint(path, c.sys, c.pour->state(), c.recipe.text);
    EXPECT_EQ(c.sys.embeddedCount, b.sys.embeddedCount);
    c.pour->run(nullptr, {}, 0.5, total);
    EXPECT_EQ(c.sys.embeddedCount, a.sys.embeddedCount);
    EXPECT_EQ(soft_state(c.sys), soft_state(a.sys)); // bit-identical
    std::filesystem::remove(path);

    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    SoftPour one(0);
    one.pour->run(nullptr, {}, 0.5, 3000);
    omp_set_num_threads(2);
    SoftPour two(0);
    two.pour->run(nullptr, {}, 0.5, 3000);
    omp_set_num_threads(saved);
    ASSERT_GT(one.sys.embeddedCount, 0u);
    EXPECT_EQ(one.sys.embeddedCount, two.sys.embeddedCount);
    EXPECT_EQ(soft_state(one.sys), soft_state(two.sys));
}

TEST(Embedding, ACheckpointWrittenRightAfterAnEmbeddingRestartsOnTheSameTrajectory)
{
    // A step that embeds fines leaves the list to be rebuilt at the next step; a
    // checkpoint taken between the two must carry that, or the restart skips the
    // rebuild (another trajectory) and finds the wall flags of the old particle count.
    const std::uint64_t total = 4000;
    SoftPour a;
    a.pour->run(nullptr, {}, 0.5, total);
    SoftPour b;
    std::uint64_t before = 0;
    while (b.sys.stepCount < total && b.sys.embeddedCount == before) {
        before = b.sys.embeddedCount;
        b.pour->run(nullptr, {}, 0.5, b.sys.stepCount + 1);
    }
    ASSERT_LT(b.sys.stepCount, total) << "the case must embed a fine before the end";
    ASSERT_GT(b.sys.embeddedCount, 0u);
    const std::string path = (std::filesystem::temp_directory_path() / "sinterbed_dem_embedding_pending.h5").string();
    writeCheckpoint(path, b.sys, b.pour->state(), RunMetadata{b.recipe.text});
    SoftPour c;
    readCheckpoint(path, c.sys, c.pour->state(), c.recipe.text);
    c.pour->run(nullptr, {}, 0.5, total);
    EXPECT_EQ(c.sys.rebuilds, a.sys.rebuilds);
    EXPECT_EQ(soft_state(c.sys), soft_state(a.sys)); // bit-identical
    std::filesystem::remove(path);
}
