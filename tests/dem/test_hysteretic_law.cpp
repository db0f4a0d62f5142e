// The hysteretic linear spring (Walton & Braun) against its definition and
// against the energy balance of an impact: loading on K1, unloading and
// reloading on K2 = K1 / e^2 from a plastic overlap d_max (1 - e^2), a rebound
// of exactly e, and the dent of an impact on a plane, d_max = v sqrt(m / K1).
#include "dem_test_support.hpp"

#include "sinterbed/dem/contact/contact_law.hpp"
#include "sinterbed/dem/io/bed_file.hpp"

#include <gtest/gtest.h>

#include <omp.h>

#include <cmath>
#include <filesystem>

using namespace sinterbed::dem;
using namespace sinterbed::dem::testing;

namespace {

// One particle-particle contact of two equal spheres of radius r (R* = r/2),
// modulus E in series with itself: K1 = 4 (E/2) (r/2) = E r.
struct OneContact {
    ContactBatch batch;
    double history = 0.0;
    std::unique_ptr<NormalLaw> law;
    OneContact(double E, double e, double r)
    {
        registerBuiltinLaws();
        PairProperties p;
        p.youngsSeries = 0.5 * E;
        p.restitution = e;
        LawParams q("normal");
        law = LawRegistry<NormalLaw>::instance().create("linear-hysteretic", p, q);
        batch.reserve(1);
        batch.push(0, 1, 0, 0, &history, Vec3::UnitX(), Vec3::Zero(), Vec3::Zero(), 0.0, r, r, 1e-4, 1e-4);
    }
    double force(double delta)
    {
        batch.delta[0] = delta;
        batch.vn[0] = 0.0;
        law->apply(batch, 0, 1, 0, LawContext{1e-6});
        return batch.fn[0];
    }
};

} // namespace

TEST(HystereticLinearLaw, LoadsOnK1UnloadsAndReloadsOnK1OverESquaredFromThePlasticOverlap)
{
    const double E = 1e5, e = 0.3, r = 2e-3;
    const double k1 = E * r, k2 = k1 / (e * e);
    OneContact c(E, e, r);
    // virgin loading
    EXPECT_NEAR(c.force(1e-4), k1 * 1e-4, 1e-9 * k1 * 1e-4);
    EXPECT_NEAR(c.force(2e-4), k1 * 2e-4, 1e-9 * k1 * 2e-4);
    // unloading from d_max = 2e-4: zero force at d_p = d_max (1 - e^2)
    const double dp = 2e-4 * (1 - e * e);
    EXPECT_NEAR(c.force(1.9e-4), k2 * (1.9e-4 - dp), 1e-9 * k2 * 1e-4);
    EXPECT_EQ(c.force(0.5 * (dp + 0.0)), 0.0) << "below the plastic overlap the surfaces touch without force";
    // reloading retraces K2 (elastic) up to d_max, then K1 again
    EXPECT_NEAR(c.force(1.95e-4), k2 * (1.95e-4 - dp), 1e-9 * k2 * 1e-4);
    EXPECT_NEAR(c.force(2.0e-4), k1 * 2e-4, 1e-9 * k1 * 2e-4);
    EXPECT_NEAR(c.force(3.0e-4), k1 * 3e-4, 1e-9 * k1 * 3e-4);
    EXPECT_DOUBLE_EQ(c.history, 3.0e-4);
    // the surfaces part: the dent is forgotten, the next contact is virgin
    EXPECT_EQ(c.force(-1e-6), 0.0);
    EXPECT_EQ(c.history, 0.0);
    EXPECT_NEAR(c.force(1e-4), k1 * 1e-4, 1e-9 * k1 * 1e-4);
}

TEST(HystereticLinearLaw, RefusesARestitutionWithoutAFiniteUnloadingStiffness)
{
    registerBuiltinLaws();
    PairProperties p;
    p.youngsSeries = 1e5;
    p.restitution = 0.0;
    try {
        LawRegistry<NormalLaw>::instance().create("linear-hysteretic", p, LawParams("interactions[1].normal"));
        FAIL() << "e = 0 accepted";
    } catch (const RecipeError& err) {
        const std::string msg = err.what();
        EXPECT_NE(msg.find("interactions[1].normal"), std::string::npos) << msg;
        EXPECT_NE(msg.find("restitution = 0"), std::string::npos) << msg;
        EXPECT_NE(msg.find("[0.01, 1]"), std::string::npos) << msg;
    }
}

// A sphere thrown at a plane of the same material (K1 = E d / 2, no gravity):
// the energy balance 1/2 m v^2 = 1/2 K1 d_max^2 gives the deepest overlap, the
// rebound is e v, and the surfaces stop pushing at d_max (1 - e^2).
TEST(HystereticLinearLaw, ImpactOnAPlaneLeavesTheDentTheEnergyBalancePredicts)
{
    for (double e : {0.1, 0.5}) {
        PairSetup s;
        s.normal = "linear-hysteretic";
        s.E = 1e5;
        s.rho = 2000;
        s.e = e;
        s.mu = 0.0;
        auto sys = makeSystem(s);
        sys->walls.push_back(std::make_unique<PlaneWall>(0, Vec3::Zero(), Vec3::UnitZ()));
        const double r = 2e-3, v = 1.6;
        const double m = s.rho * 4.0 / 3.0 * M_PI * r * r * r;
        const double k1 = s.E * r;
        const double dMax = v * std::sqrt(m / k1);
        const double tStiff = M_PI * std::sqrt(m * e * e / k1);
        sys->dt = tStiff / 400;
        sys->skin = 0.2 * r;
        sys->domainLo = Vec3::Constant(-0.1);
        sys->domainHi = Vec3::Constant(0.1);
        sys->addParticle(0, r, Vec3(0, 0, r + 1e-7), Vec3(0, 0, -v));
        double deepest = 0, forceEndsAt = -1;
        for (int k = 0; k < 5000000 && sys->p.x[0].z() < r + 1e-6; ++k) {
            const double vzBefore = sys->p.v[0].z();
            sys->step();
            deepest = std::max(deepest, r - sys->p.x[0].z());
            if (forceEndsAt < 0 && vzBefore > 0 && sys->p.v[0].z() == vzBefore) forceEndsAt = r - sys->p.x[0].z();
        }
        EXPECT_NEAR(deepest, dMax, 0.01 * dMax) << "e=" << e;
        EXPECT_NEAR(sys->p.v[0].z() / v, e, 0.01 * e) << "e=" << e;
        const double dPlastic = dMax * (1 - e * e);
        EXPECT_NEAR(forceEndsAt, dPlastic, 0.01 * dMax) << "e=" << e;
    }
}

// The plastic overlap is contact history: a pour of soft granules on the
// hysteretic law restarts from a checkpoint on the same trajectory and gives
// the same bed on one and two threads.
namespace {

const char* kSoftPour = R"(
seed = 11
[[materials]]
name = "granule"
density = 2000
youngs_modulus = 1e5
poisson_ratio = 0.25
[[interactions]]
materials = ["granule", "granule"]
normal = "linear-hysteretic"
restitution = 0.1
friction = 1.0
rolling = "constant-torque"
rolling_friction = 0.15
[pot]
diameter = 0.03
height = 0.06
[particles]
material = "granule"
sieve = [ { lower = 0.002, upper = 0.003, mass_fraction = 0.5 },
          { lower = 0.003, upper = 0.005, mass_fraction = 0.5 } ]
[pour]
zone_bottom = 0.01
initial_velocity = -1.0
mass_rate = 0.5
batch_interval = 0.005
target_count = 200
[settle]
min_time = 0.05
max_time = 0.05
[checks]
max_overlap_ratio = 1.0  # soft granules: impact dents of ~20 % of a radius, and more under load
)";

} // namespace

TEST(HystereticLinearLaw, SoftPourRestartsOnTheSameTrajectoryAndIgnoresTheThreadCount)
{
    const std::uint64_t total = 6000, half = 3000;
    RecipePour a(kSoftPour);
    a.pour->run(nullptr, {}, 0.5, total);
    ASSERT_GT(a.sys.p.size(), 100u);
    ASSERT_GT(a.sys.dt, 0.0);

    RecipePour b(kSoftPour);
    b.pour->run(nullptr, {}, 0.5, half);
    const std::string path = (std::filesystem::temp_directory_path() / "sinterbed_dem_hysteretic.h5").string();
    writeCheckpoint(path, b.sys, b.pour->state(), RunMetadata{b.recipe.text});
    RecipePour c(kSoftPour);
    readCheckpoint(path, c.sys, c.pour->state(), c.recipe.text);
    c.pour->run(nullptr, {}, 0.5, total);
    EXPECT_EQ(trajectoryState(c.sys), trajectoryState(a.sys));
    // the checkpoint was taken with contacts on the plastic branch (pairs in contact at both times)
    EXPECT_GT(b.sys.contactStats().pairContacts, 20u);
    EXPECT_GT(b.sys.contactStats().wallContacts, 20u);
    EXPECT_GT(a.sys.contactStats().pairContacts, 20u);
    std::filesystem::remove(path);

    // parallelMin 0: the force pass is threaded even for a few hundred particles
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    RecipePour one(kSoftPour, 0);
    one.pour->run(nullptr, {}, 0.5, half);
    omp_set_num_threads(2);
    RecipePour two(kSoftPour, 0);
    two.pour->run(nullptr, {}, 0.5, half);
    omp_set_num_threads(saved);
    EXPECT_GT(one.sys.contactStats().pairContacts, 20u);
    EXPECT_EQ(trajectoryState(one.sys), trajectoryState(two.sys));
}
