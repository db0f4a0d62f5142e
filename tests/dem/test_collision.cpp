// Binary collisions against theory: restitution of both normal laws, and the
// Hertz contact duration.
#include "dem_test_support.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace sinterbed::dem;
using namespace sinterbed::dem::testing;

namespace {

struct CollisionResult {
    double restitution;
    double contactTime;
};

// Two equal spheres approach head-on at relative speed 2 v; measure the
// relative speed after separation and the time spent overlapping.
CollisionResult collide(const PairSetup& s, double r, double v, double dt)
{
    auto sys = makeSystem(s);
    sys->dt = dt;
    sys->skin = 0.2 * r;
    sys->domainLo = Vec3::Constant(-0.1);
    sys->domainHi = Vec3::Constant(0.1);
    sys->addParticle(0, r, Vec3(-r - 0.5 * v * 5 * dt, 0, 0), Vec3(v, 0, 0));
    sys->addParticle(0, r, Vec3(r + 0.5 * v * 5 * dt, 0, 0), Vec3(-v, 0, 0));
    double tIn = -1, tOut = -1;
    for (int k = 0; k < 10000000 && tOut < 0; ++k) {
        sys->step();
        const double gap = (sys->p.x[1] - sys->p.x[0]).norm() - 2 * r;
        // Interpolate the crossing of zero overlap between steps.
        if (tIn < 0 && gap < 0) tIn = sys->time;
        if (tIn >= 0 && gap > 0) tOut = sys->time;
    }
    const Vec3 dv = sys->p.v[1] - sys->p.v[0];
    const Vec3 dx = (sys->p.x[1] - sys->p.x[0]).normalized();
    return {dv.dot(dx) / (2 * v), tOut - tIn};
}

double hertzDuration(const PairSetup& s, double r, double v)
{
    // Independent closed form: t = 2.9432 (15 m* / (16 E* sqrt(R*)))^(2/5) v^(-1/5)
    const double m = s.rho * 4.0 / 3.0 * M_PI * r * r * r;
    const double mEff = 0.5 * m, rEff = 0.5 * r;
    const double Eeff = s.E / (2 * (1 - s.nu * s.nu));
    const double vrel = 2 * v;
    const double dmax = std::pow(15.0 * mEff * vrel * vrel / (16.0 * Eeff * std::sqrt(rEff)), 0.4);
    return 2.9432 * dmax / vrel;
}

} // namespace

class RestitutionTest : public ::testing::TestWithParam<std::tuple<std::string, double>> {};

TEST_P(RestitutionTest, BinaryCollisionReturnsInputWithinOnePercent)
{
    PairSetup s;
    s.normal = std::get<0>(GetParam());
    s.e = std::get<1>(GetParam());
    s.mu = 0.0;
    const double r = 1.5e-3, v = 0.5;
    const double tc = hertzDuration(s, r, v);
    const CollisionResult res = collide(s, r, v, tc / 2000);
    EXPECT_NEAR(res.restitution, s.e, 0.01 * s.e) << s.normal << " e=" << s.e;
}

INSTANTIATE_TEST_SUITE_P(BothLaws, RestitutionTest,
                         ::testing::Combine(::testing::Values("hertz", "linear", "linear-hysteretic"), ::testing::Values(0.1, 0.5, 0.77, 0.95)));

TEST(HertzContact, DurationMatchesTheoryWithinTwoPercent)
{
    PairSetup s;
    s.e = 1.0;
    s.mu = 0.0;
    for (double v : {0.1, 1.0, 3.0}) {
        const double r = 1.5e-3;
        const double tc = hertzDuration(s, r, v);
        const CollisionResult res = collide(s, r, v, tc / 400);
        EXPECT_NEAR(res.contactTime, tc, 0.02 * tc) << "v=" << v;
        EXPECT_NEAR(res.restitution, 1.0, 1e-3);
    }
}

TEST(WallContact, RestitutionOnPlaneEqualsInput)
{
    for (const char* law : {"hertz", "linear"}) {
        PairSetup s;
        s.normal = law;
        s.e = 0.77;
        auto sys = makeSystem(s);
        const double r = 1.5e-3, v = 1.0;
        sys->walls.push_back(std::make_unique<PlaneWall>(0, Vec3::Zero(), Vec3::UnitZ()));
        sys->dt = 2e-7;
        sys->skin = 0.2 * r;
        sys->domainLo = Vec3::Constant(-0.1);
        sys->domainHi = Vec3::Constant(0.1);
        sys->addParticle(0, r, Vec3(0, 0, r + 1e-5), Vec3(0, 0, -v));
        for (int k = 0; k < 200000 && !(sys->p.v[0].z() > 0 && sys->p.x[0].z() > r + 1e-6); ++k) sys->step();
        EXPECT_NEAR(sys->p.v[0].z() / v, 0.77, 0.0077) << law;
    }
}

// linear-size: Rocky-style stiffness from particle size, each body a spring E d in series.
// Two equal spheres: kn = E r; a sphere on a wall of the same material: kn = E d / 2.
// The contact of a linear spring lasts pi / (w0 sqrt(1 - beta^2)), w0 = sqrt(kn / m*).
TEST(LinearSizeContact, DurationFollowsSizeStiffnessForPairsAndWalls)
{
    PairSetup s;
    s.normal = "linear-size";
    s.e = 0.5;
    s.mu = 0.0;
    const double r = 2e-3, v = 0.3;
    const double m = s.rho * 4.0 / 3.0 * M_PI * r * r * r;
    const double beta = std::log(s.e) / std::sqrt(M_PI * M_PI + std::log(s.e) * std::log(s.e));
    const double tPair = M_PI / (std::sqrt(s.E * r / (0.5 * m)) * std::sqrt(1 - beta * beta));
    const CollisionResult res = collide(s, r, v, tPair / 2000);
    EXPECT_NEAR(res.contactTime, tPair, 0.01 * tPair);
    EXPECT_NEAR(res.restitution, s.e, 0.01 * s.e);

    auto sys = makeSystem(s);
    sys->walls.push_back(std::make_unique<PlaneWall>(0, Vec3::Zero(), Vec3::UnitZ()));
    sys->gravity = Vec3::Zero();
    const double tWall = M_PI / (std::sqrt(s.E * r / m) * std::sqrt(1 - beta * beta));
    sys->dt = tWall / 2000;
    sys->skin = 0.2 * r;
    sys->domainLo = Vec3::Constant(-0.1);
    sys->domainHi = Vec3::Constant(0.1);
    sys->addParticle(0, r, Vec3(0, 0, r + 1e-6), Vec3(0, 0, -v));
    double tIn = -1, tOut = -1;
    for (int k = 0; k < 1000000 && tOut < 0; ++k) {
        sys->step();
        const double gap = sys->p.x[0].z() - r;
        if (tIn < 0 && gap < 0) tIn = sys->time;
        if (tIn >= 0 && gap > 0) tOut = sys->time;
    }
    EXPECT_NEAR(tOut - tIn, tWall, 0.01 * tWall);
}
