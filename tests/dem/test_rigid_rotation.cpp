// Rigid-body rotation by the principal-axis splitting against what free and
// driven rotation must do: a free asymmetric body keeps its world angular
// momentum (to rounding) and its energy (bounded, 1e-6) over 1e5 steps; spun
// about its intermediate axis it flips (Dzhanibekov), about its largest and
// smallest it does not; a symmetric top's body-frame momentum precesses at
// (1/I3 - 1/I1) L3; a constant torque on an isotropic body gives L0 + tau t and
// the angle of a uniformly accelerated turn.
#include "sinterbed/dem/shape/rigid_rotation.hpp"

#include <gtest/gtest.h>

#include <cmath>

using namespace sinterbed::dem;

namespace {

RigidRotation body(const Vec3& inertia, const Vec3& bodyMomentum)
{
    RigidRotation r;
    r.inertia = inertia;
    r.momentum = bodyMomentum;
    r.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.7, Vec3(1, -2, 0.5).normalized()));
    return r;
}

} // namespace

TEST(RigidRotation, FreeTumblingKeepsMomentumAndEnergy)
{
    RigidRotation r = body(Vec3(1.0, 2.0, 3.0), Vec3(0.3, 1.0, 0.2));
    const Vec3 L0 = r.worldMomentum();
    const double E0 = r.kineticEnergy();
    double worstE = 0.0, worstL = 0.0;
    for (int k = 0; k < 100000; ++k) {
        r.drift(1e-3);
        worstE = std::max(worstE, std::abs(r.kineticEnergy() / E0 - 1.0));
        worstL = std::max(worstL, (r.worldMomentum() - L0).norm() / L0.norm());
    }
    EXPECT_LT(worstE, 1e-6);
    EXPECT_LT(worstL, 1e-10);
    EXPECT_NEAR(r.orientation.norm(), 1.0, 1e-14);
}

TEST(RigidRotation, IntermediateAxisFlipsTheOthersDoNot)
{
    const Vec3 I(1.0, 2.0, 3.0);
    auto extreme = [&](int axis) {
        Vec3 L = Vec3::Constant(1e-3);
        L[axis] = I[axis]; // about 1 rad/s about that axis, slightly off it
        RigidRotation r = body(I, L);
        double lowest = 1.0;
        for (int k = 0; k < 60000; ++k) {
            r.drift(1e-3);
            lowest = std::min(lowest, r.momentum[axis] / r.momentum.norm());
        }
        return lowest;
    };
    EXPECT_LT(extreme(1), -0.99); // the intermediate axis turns over within 60 s
    EXPECT_GT(extreme(0), 0.999);
    EXPECT_GT(extreme(2), 0.999);
}

namespace {

// The splitting is of second order: the error against the closed form falls as h^2.
double symmetricTopError(double h)
{
    const double I1 = 2.0, I3 = 0.5, t = 20.0;
    const Vec3 L0(0.4, -0.1, 1.5);
    RigidRotation r = body(Vec3(I1, I1, I3), L0);
    const int n = static_cast<int>(std::lround(t / h));
    for (int k = 0; k < n; ++k) r.drift(h);
    const double angle = -L0.z() * (1.0 / I3 - 1.0 / I1) * t;
    const Vec3 expected(std::cos(angle) * L0.x() - std::sin(angle) * L0.y(),
                        std::sin(angle) * L0.x() + std::cos(angle) * L0.y(), L0.z());
    return (r.momentum - expected).norm() / L0.norm();
}

} // namespace

TEST(RigidRotation, SymmetricTopPrecessesAtTheEulerRate)
{
    const double coarse = symmetricTopError(2e-3), fine = symmetricTopError(1e-3);
    EXPECT_LT(fine, 1e-7);
    EXPECT_NEAR(coarse / fine, 4.0, 0.3);
}

namespace {

// Turned about the fixed axis by (L0 t + tau t^2 / 2) / I, to second order in h; the
// momentum L0 + tau t exactly (the kicks are exact for a constant torque).
double constantTorqueAngleError(double h)
{
    const double I = 0.25, t = 4.0;
    const Vec3 axis = Vec3(1, 2, 2) / 3.0, tau = 0.3 * axis;
    RigidRotation r;
    r.inertia = Vec3::Constant(I);
    r.momentum = 0.5 * axis; // in the body frame, which starts as the world frame
    const int n = static_cast<int>(std::lround(t / h));
    for (int k = 0; k < n; ++k) {
        r.kick(tau, 0.5 * h);
        r.drift(h);
        r.kick(tau, 0.5 * h);
    }
    EXPECT_LT((r.worldMomentum() - (0.5 + 0.3 * t) * axis).norm(), 1e-12);
    const double turned = (0.5 * t + 0.5 * 0.3 * t * t) / I;
    const Eigen::AngleAxisd got(r.orientation);
    EXPECT_LT(std::abs(std::abs(got.axis().dot(axis)) - 1.0), 1e-9);
    const double signedAngle = got.axis().dot(axis) > 0 ? got.angle() : -got.angle();
    return std::abs(std::remainder(signedAngle - turned, 2 * M_PI)) / turned;
}

} // namespace

TEST(RigidRotation, ConstantTorqueOnAnIsotropicBody)
{
    const double coarse = constantTorqueAngleError(2e-3), fine = constantTorqueAngleError(1e-3);
    EXPECT_LT(fine, 1e-6);
    EXPECT_NEAR(coarse / fine, 4.0, 0.3);
}
