// The flow's sample points of a particle: a sphere's fill its ball; a shaped
// granule's fill its own body, turned by its orientation and scaled by its
// equal-volume diameter. Against the body's exact mass properties: the points'
// second moment about the centre is R J R^T d^2 (J the principal inertia per
// mass), which also tells a turn from its inverse for a body of three distinct
// moments; and every point lies inside the body's bounding ball.
#include "sinterbed/cfd/particle_samples.hpp"
#include "sinterbed/dem/shape/rounded_solid.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace sinterbed;

namespace {

coupling::BodyShape bodyOf(const dem::RoundedSolid& s)
{
    coupling::BodyShape b;
    for (const dem::Vec3& v : s.core.vertices) b.coreVertices.push_back({v.x(), v.y(), v.z()});
    b.rounding = s.rounding;
    b.sphericity = s.sphericity;
    b.boundingRadius = s.boundingRadius;
    return b;
}

} // namespace

TEST(ParticleSamples, SphereSamplesFillTheBall)
{
    coupling::ParticleBed bed;
    bed.position = {{0.1, -0.2, 0.3}};
    bed.radius = {0.002};
    bed.material = {0};
    const coupling::ParticleSamples samples(bed, 64);
    // whole shells of whole direction sets: 3 x 21
    EXPECT_EQ(samples.perParticle(), 63);
    EXPECT_EQ(samples.sphericity(bed, 0), 1.0);
    double r2 = 0;
    for (int k = 0; k < samples.perParticle(); ++k) {
        const auto p = samples.point(bed, 0, k);
        const double d2 = std::pow(p[0] - 0.1, 2) + std::pow(p[1] + 0.2, 2) + std::pow(p[2] - 0.3, 2);
        EXPECT_LE(d2, 0.002 * 0.002 * (1 + 1e-12));
        r2 += d2;
    }
    // the ball's mean squared radius 3/5 r^2, to the shells' resolution
    EXPECT_NEAR(r2 / samples.perParticle(), 0.6 * 0.002 * 0.002, 0.03 * 0.6 * 0.002 * 0.002);
}

TEST(ParticleSamples, ShapedSamplesFillTheTurnedBody)
{
    // an elongated, flat random polyhedron: three distinct principal moments
    dem::ShapeSpec spec;
    spec.kind = dem::ShapeKind::Polyhedron;
    spec.corners = 10;
    spec.elongation = 0.6;
    spec.flatness = 0.5;
    spec.rounding = 0.2;
    const dem::RoundedSolid solid = dem::makeRoundedSolid(spec);
    ASSERT_GT(solid.principalInertiaPerMass[1] - solid.principalInertiaPerMass[0], 0.005);
    ASSERT_GT(solid.principalInertiaPerMass[2] - solid.principalInertiaPerMass[1], 0.005);
    const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()));
    const Eigen::Vector3d x(0.01, 0.02, 0.05);
    const double d = 0.004;
    coupling::ParticleBed bed;
    bed.position = {{x.x(), x.y(), x.z()}};
    bed.radius = {0.5 * d};
    bed.material = {0};
    bed.orientation = {{q.w(), q.x(), q.y(), q.z()}};
    bed.shapes = {bodyOf(solid)};
    const coupling::ParticleSamples samples(bed, 4096);
    ASSERT_EQ(samples.perParticle(), 4096);
    EXPECT_EQ(samples.sphericity(bed, 0), solid.sphericity);
    Eigen::Matrix3d m = Eigen::Matrix3d::Zero();
    Eigen::Vector3d mean = Eigen::Vector3d::Zero();
    const Eigen::Matrix3d R = q.toRotationMatrix();
    for (int k = 0; k < samples.perParticle(); ++k) {
        const auto p = samples.point(bed, 0, k);
        const Eigen::Vector3d r = Eigen::Vector3d(p[0], p[1], p[2]) - x;
        mean += r;
        m += r * r.transpose();
        EXPECT_LE(r.norm(), solid.boundingRadius * d * (1 + 1e-12));
    }
    mean /= samples.perParticle();
    m /= samples.perParticle();
    EXPECT_LT(mean.norm(), 0.01 * d);
    const Eigen::Matrix3d J = m.trace() * Eigen::Matrix3d::Identity() - m;
    const Eigen::Matrix3d exact = R * Eigen::Matrix3d(solid.principalInertiaPerMass.asDiagonal()) * R.transpose() * d * d;
    EXPECT_LT((J - exact).norm() / exact.norm(), 0.015) << J << "\n" << exact;
    // the inverse turn puts the flat axis elsewhere: far off
    const Eigen::Matrix3d inverse = R.transpose() * Eigen::Matrix3d(solid.principalInertiaPerMass.asDiagonal()) * R * d * d;
    EXPECT_GT((J - inverse).norm() / exact.norm(), 0.05);
}

TEST(ParticleSamples, NoSamplesIsRefused)
{
    coupling::ParticleBed bed;
    bed.position = {{0, 0, 0}};
    bed.radius = {0.001};
    bed.material = {0};
    EXPECT_THROW(coupling::ParticleSamples(bed, 0), std::runtime_error);
}
