// Shape statistics of a bed against their closed forms: axes all parallel have
// nematic order 1 and P2 1 (vertical) or -1/2 (horizontal); axes spread evenly
// over the sphere have order near 0 (to the sampling's 1/sqrt(N)); axes spread
// evenly in the horizontal plane have order 1/4 with P2 -1/2; and a bed of two
// shapes has the number and volume means of their sphericities.
#include "sinterbed/dem/shape/shape_statistics.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace sinterbed::dem;

TEST(ShapeStatistics, ParallelAxesAreFullyOrdered)
{
    const AxisOrder up = axisOrder(std::vector<Vec3>(50, Vec3::UnitZ()));
    EXPECT_NEAR(up.nematicOrder, 1.0, 1e-12);
    EXPECT_NEAR(up.directorTiltDeg, 0.0, 1e-6);
    EXPECT_NEAR(up.verticalP2, 1.0, 1e-12);
    std::vector<Vec3> flat(50, Vec3::UnitX());
    flat[3] = -Vec3::UnitX(); // an axis and its reverse are the same axis
    const AxisOrder lying = axisOrder(flat);
    EXPECT_NEAR(lying.nematicOrder, 1.0, 1e-12);
    EXPECT_NEAR(lying.directorTiltDeg, 90.0, 1e-6);
    EXPECT_NEAR(lying.verticalP2, -0.5, 1e-12);
    EXPECT_FALSE(axisOrder({}).defined);
}

TEST(ShapeStatistics, RandomAxesHaveNoOrder)
{
    std::mt19937 g(11);
    std::normal_distribution<double> n;
    std::vector<Vec3> sphere, plane;
    for (int i = 0; i < 20000; ++i) {
        sphere.push_back(Vec3(n(g), n(g), n(g)).normalized());
        plane.push_back(Vec3(n(g), n(g), 0).normalized());
    }
    const AxisOrder iso = axisOrder(sphere);
    EXPECT_LT(iso.nematicOrder, 0.03);
    EXPECT_NEAR(iso.verticalP2, 0.0, 0.02);
    const AxisOrder planar = axisOrder(plane);
    EXPECT_NEAR(planar.nematicOrder, 0.25, 0.02);
    EXPECT_NEAR(planar.verticalP2, -0.5, 1e-12);
}

TEST(ShapeStatistics, SphericityMeansByNumberAndByVolume)
{
    StoredBed bed;
    StoredShape a, b;
    a.sphericity = 0.8;
    a.principalInertiaPerMass = Vec3(0.08, 0.1, 0.12);
    b.sphericity = 1.0;
    b.principalInertiaPerMass = Vec3::Constant(0.1);
    bed.shapes = {a, b};
    // three granules of material 0 at radius 1 mm, one of material 1 at 2 mm
    for (int i = 0; i < 4; ++i) {
        bed.particles.add(std::uint32_t(i), std::uint16_t(i == 3), i == 3 ? 0.002 : 0.001, 1, 1, Vec3::Zero(),
                          Vec3::Zero());
        bed.orientation.push_back(Eigen::Quaterniond(Eigen::AngleAxisd(M_PI / 2, Vec3::UnitY())));
    }
    const ShapeStatistics s = shapeStatistics(bed);
    EXPECT_EQ(s.granules, 4u);
    EXPECT_NEAR(s.sphericityByNumber, (3 * 0.8 + 1.0) / 4, 1e-12);
    EXPECT_NEAR(s.sphericityByVolume, (3 * 0.8 + 8 * 1.0) / 11, 1e-12);
    EXPECT_EQ(s.sphericityMin, 0.8);
    EXPECT_EQ(s.sphericityMax, 1.0);
    // the turn about y by 90 deg stands the long (body x) axis up and lays the short one down;
    // the sphere has neither
    ASSERT_TRUE(s.longAxis.defined);
    EXPECT_EQ(s.longAxis.granules, 3u);
    EXPECT_NEAR(s.longAxis.verticalP2, 1.0, 1e-12);
    EXPECT_NEAR(s.shortAxis.verticalP2, -0.5, 1e-12);
    bed.orientation.clear();
    EXPECT_THROW(shapeStatistics(bed), DemError);
}
