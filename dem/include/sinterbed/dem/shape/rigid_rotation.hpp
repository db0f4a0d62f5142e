// Rotation of a rigid body with a full inertia tensor: orientation as a unit
// quaternion (body to world), angular momentum kept in the body's principal
// frame. One step is the symmetric splitting of the free rotation into exact
// rotations about the principal axes, x(h/2) y(h/2) z(h) y(h/2) x(h/2)
// (Dullweber, Leimkuhler & McLachlan, J. Chem. Phys. 107, 1997): each sub-flow
// turns the body about one principal axis and its body-frame momentum the other
// way, so the world-frame angular momentum is kept to rounding, the scheme is
// symplectic and time-reversible, and the kinetic energy error stays bounded at
// O(h^2) instead of drifting. An external torque enters as half kicks of the
// momentum around that free flight, in velocity-Verlet fashion.
#pragma once
#include "sinterbed/dem/types.hpp"

#include <cmath>

namespace sinterbed::dem {

struct RigidRotation {
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity(); ///< body (principal) frame to world
    Vec3 momentum = Vec3::Zero(); ///< angular momentum in the principal frame (kg m^2/s)
    Vec3 inertia = Vec3::Ones();  ///< principal moments (kg m^2), > 0

    /// Angular velocity in the body frame and in the world frame (rad/s).
    Vec3 bodyAngularVelocity() const { return momentum.cwiseQuotient(inertia); }
    Vec3 angularVelocity() const { return orientation * bodyAngularVelocity(); }
    /// Angular momentum in the world frame.
    Vec3 worldMomentum() const { return orientation * momentum; }
    /// Rotational kinetic energy (J).
    double kineticEnergy() const { return 0.5 * momentum.dot(bodyAngularVelocity()); }

    /// Half kick: the world torque over time h/2 (velocity-Verlet's first or last part).
    void kick(const Vec3& worldTorque, double halfStep)
    {
        momentum += orientation.conjugate() * (worldTorque * halfStep);
    }

    /// Free flight over time h (no torque).
    void drift(double h)
    {
        turnAbout(0, 0.5 * h);
        turnAbout(1, 0.5 * h);
        turnAbout(2, h);
        turnAbout(1, 0.5 * h);
        turnAbout(0, 0.5 * h);
        orientation.normalize();
    }

private:
    // cos x and sin x. A step turns a body by far less than 0.05 rad, where the Taylor series
    // to x^10 and x^9 are exact to rounding (the next terms are below 1e-20 of the first) and
    // cost a few multiplications instead of the library's argument reduction.
    static void halfAngleCosSin(double x, double& c, double& s)
    {
        if (std::abs(x) >= 0.05) {
            c = std::cos(x);
            s = std::sin(x);
            return;
        }
        // products with the reciprocals: a division by a constant stays a division
        constexpr double k6 = 1.0 / 6, k20 = 1.0 / 20, k42 = 1.0 / 42, k72 = 1.0 / 72;
        constexpr double k12 = 1.0 / 12, k30 = 1.0 / 30, k56 = 1.0 / 56, k90 = 1.0 / 90;
        const double x2 = x * x;
        s = x * (1 - x2 * k6 * (1 - x2 * k20 * (1 - x2 * k42 * (1 - x2 * k72))));
        c = 1 - 0.5 * x2 * (1 - x2 * k12 * (1 - x2 * k30 * (1 - x2 * k56 * (1 - x2 * k90))));
    }

    // The exact flow of the kinetic energy's part momentum_k^2 / (2 I_k) over time t: the
    // body turns by phi = t momentum_k / I_k about its axis k, its body-frame momentum by -phi.
    // One sine and cosine of phi/2 serve both turns (the quaternion takes the half angle, the
    // momentum's plane rotation the double-angle formulas): they dominated the bodies' motion.
    void turnAbout(int k, double t)
    {
        const double half = 0.5 * t * momentum[k] / inertia[k];
        double c2, s2;
        halfAngleCosSin(half, c2, s2);
        const double c = c2 * c2 - s2 * s2, s = 2 * s2 * c2;
        const int i = (k + 1) % 3, j = (k + 2) % 3;
        const double mi = momentum[i], mj = momentum[j];
        momentum[i] = c * mi + s * mj;
        momentum[j] = c * mj - s * mi;
        Vec3 axis = Vec3::Zero();
        axis[k] = s2;
        orientation = orientation * Eigen::Quaterniond(c2, axis.x(), axis.y(), axis.z());
    }
};

} // namespace sinterbed::dem
