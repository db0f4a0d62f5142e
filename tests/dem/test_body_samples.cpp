// The flow's points through a rounded body against the body's exact mass
// properties (the closed-form partition of rounded_solid): their count is the
// one asked for, they lie inside the bounding ball, their mean is the centroid
// and their second moment the body's inertia per mass, to the accuracy of a
// low-discrepancy sequence; and for the sphere, the ball's 3/5 r^2.
#include "sinterbed/dem/shape/body_samples.hpp"
#include "sinterbed/dem/shape/rounded_solid.hpp"

#include <gtest/gtest.h>

using namespace sinterbed::dem;

namespace {

// The points' inertia per mass about the origin, in the body frame.
Eigen::Matrix3d inertiaPerMass(const std::vector<Vec3>& pts)
{
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    for (const Vec3& p : pts) m += p * p.transpose();
    m /= double(pts.size());
    return m.trace() * Eigen::Matrix3d::Identity() - m;
}

Vec3 mean(const std::vector<Vec3>& pts)
{
    Vec3 c = Vec3::Zero();
    for (const Vec3& p : pts) c += p;
    return c / double(pts.size());
}

} // namespace

TEST(BodySamples, MomentsOfShapedBodiesMatchTheirExactInertia)
{
    std::vector<ShapeSpec> specs{platonicShape("tetrahedron", 0.15), platonicShape("cube", 0.3)};
    ShapeSpec poly;
    poly.kind = ShapeKind::Polyhedron;
    poly.corners = 12;
    poly.elongation = 0.6;
    poly.flatness = 0.5;
    poly.rounding = 0.2;
    specs.push_back(poly);
    for (std::size_t k = 0; k < specs.size(); ++k) {
        const RoundedSolid s = makeRoundedSolid(specs[k]);
        const std::vector<Vec3> pts = bodySamples(s.core, s.rounding, s.boundingRadius, 4096);
        ASSERT_EQ(pts.size(), 4096u) << k;
        for (const Vec3& p : pts) ASSERT_LE(p.norm(), s.boundingRadius * (1 + 1e-12)) << k;
        // the centroid is the origin: the mean is off by a small fraction of the radius
        EXPECT_LT(mean(pts).norm(), 0.006 * s.boundingRadius) << k;
        const Eigen::Matrix3d J = inertiaPerMass(pts);
        const Eigen::Matrix3d exact = s.principalInertiaPerMass.asDiagonal();
        EXPECT_LT((J - exact).norm() / exact.norm(), 0.015) << k << "\n" << J << "\n" << exact;
    }
}

TEST(BodySamples, MoreSamplesComeCloserToTheBody)
{
    const RoundedSolid s = makeRoundedSolid(platonicShape("cube", 0.2));
    const Eigen::Matrix3d exact = s.principalInertiaPerMass.asDiagonal();
    auto error = [&](int n) {
        return (inertiaPerMass(bodySamples(s.core, s.rounding, s.boundingRadius, n)) - exact).norm() / exact.norm();
    };
    EXPECT_LT(error(8192), error(64));
    EXPECT_LT(error(8192), 0.01);
}

TEST(BodySamples, BallSamplesHaveTheBallsRadiusOfGyration)
{
    // a point core swept by r = 1/2: mean |x|^2 = 3/5 r^2
    const ConvexCore point{{Vec3::Zero()}};
    const std::vector<Vec3> pts = bodySamples(point, 0.5, 0.5, 2000);
    double r2 = 0;
    for (const Vec3& p : pts) r2 += p.squaredNorm();
    EXPECT_NEAR(r2 / double(pts.size()), 0.6 * 0.25, 0.003);
}

TEST(BodySamples, BadArgumentsAreRefused)
{
    const ConvexCore point{{Vec3::Zero()}};
    EXPECT_THROW(bodySamples(point, 0.5, 0.5, 0), DemError);
    EXPECT_THROW(bodySamples(point, 0.0, 0.5, 10), DemError);
    EXPECT_THROW(bodySamples(point, 0.5, -1.0, 10), DemError);
    // a body far outside the ball the sequence covers
    const ConvexCore away{{Vec3(10, 0, 0)}};
    EXPECT_THROW(bodySamples(away, 0.5, 0.5, 10), DemError);
}
