// What a settle cut off by max_time reports as still moving.
#include "sinterbed/dem/moving_particles.hpp"

#include "dem_test_support.hpp"
#include "sinterbed/dem/shape/rounded_shapes.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace sinterbed::dem;

namespace {
void addGranule(ParticleStore& p, double r, const Vec3& v)
{
    const double m = 2000.0 * 4.0 / 3.0 * M_PI * r * r * r;
    p.add(static_cast<std::uint32_t>(p.size()), 0, r, m, 0.4 * m * r * r, Vec3(0, 0, 0.01 * p.size()), v);
}
} // namespace

TEST(MovingParticles, CountsTheParticlesAtOrAboveTheSpeedWithTheirSizesMassAndDirection)
{
    ParticleStore p;
    addGranule(p, 5e-3, Vec3(0, 0, -0.01));          // a still granule
    addGranule(p, 1e-4, Vec3(0.1, 0, -0.6));         // a fine falling at 0.608 m/s, 9.5 deg off vertical
    addGranule(p, 2e-4, Vec3(0.5, 0, 0.0));          // a fine moving sideways at exactly 0.5 m/s
    addGranule(p, 5e-3, Vec3(0, 0, 0.49));           // below the speed
    const MovingParticles m = movingParticles(p, 0.5);
    EXPECT_EQ(m.count, 2u);
    EXPECT_EQ(m.falling, 1u);
    EXPECT_DOUBLE_EQ(m.minRadius, 1e-4);
    EXPECT_DOUBLE_EQ(m.maxRadius, 2e-4);
    // mass ~ r^3: (0.1^3 + 0.2^3) / (5^3 + 0.1^3 + 0.2^3 + 5^3) of the bed
    EXPECT_NEAR(m.massFraction, (1e-3 + 8e-3) / (250 + 9e-3), 1e-15);
}

TEST(MovingParticles, ShapedGranulesAreSizedByTheirEqualVolumeRadius)
{
    // a rounded tetrahedron's bounding ball is about 1.7 times its equal-volume one
    DemSystem sys;
    sys.materials = {Material{"ore"}};
    sys.shape = std::make_unique<RoundedShapes>(
        std::vector<RoundedSolid>{makeRoundedSolid(platonicShape("tetrahedron", 0.2))});
    sys.addParticle(0, 0.002, Vec3::Zero(), Vec3(0, 0, -1));
    ASSERT_GT(sys.p.radius[0], 0.003);
    const MovingParticles m = movingParticles(sys.p, 0.5);
    EXPECT_EQ(m.count, 1u);
    EXPECT_DOUBLE_EQ(m.minRadius, 0.002);
    EXPECT_DOUBLE_EQ(m.maxRadius, 0.002);
}

TEST(MovingParticles, NothingAboveTheSpeedGivesZeros)
{
    ParticleStore p;
    addGranule(p, 1e-3, Vec3(0, 0, -0.1));
    const MovingParticles m = movingParticles(p, 0.5);
    EXPECT_EQ(m.count, 0u);
    EXPECT_EQ(m.falling, 0u);
    EXPECT_EQ(m.massFraction, 0.0);
    EXPECT_EQ(m.maxRadius, 0.0);
}

// The settle's speed rule with and without an allowance for fast fines: a fine falling at
// 0.6 m/s beside a granule at rest holds the settle back unless the allowance covers its
// share of the mass; a granule as fast is never covered by a small allowance.
TEST(MovingParticles, SettleAllowsFastFinesOnlyUpToTheirMassShare)
{
    auto settleMet = [](const std::string& fastLine, double fineRadius, double fineSpeed) {
        const std::string text = sinterbed::dem::testing::smallGlassPour(1) +
                                 "kinetic_energy_per_particle = 1.0\nmax_speed = 0.5\n" + fastLine;
        sinterbed::dem::testing::RecipePour r(text);
        r.sys.addParticle(0, 5e-3, Vec3(0, 0, 0.005));
        const std::uint32_t k = r.sys.addParticle(0, fineRadius, Vec3(0, 0, 0.02));
        r.sys.p.v[k] = Vec3(0, 0, -fineSpeed);
        return r.pour->settleCriteriaMet();
    };
    // mass share of a 0.1 mm fine beside a 5 mm granule: (0.1/5)^3 / (1 + (0.1/5)^3) = 8.0e-6
    EXPECT_TRUE(settleMet("", 1e-4, 0.4));                                 // slower than max_speed
    EXPECT_FALSE(settleMet("", 1e-4, 0.6));                                // no allowance
    EXPECT_FALSE(settleMet("fast_mass_fraction = 7e-6\n", 1e-4, 0.6));     // allowance below its share
    EXPECT_TRUE(settleMet("fast_mass_fraction = 9e-6\n", 1e-4, 0.6));      // allowance above it
    EXPECT_FALSE(settleMet("fast_mass_fraction = 1e-3\n", 2e-3, 0.6));     // a 4 mm granule: 6 % of the mass
}
