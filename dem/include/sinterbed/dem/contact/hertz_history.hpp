// The common contact model "normal hertz + tangential history, no rolling
// resistance, no adhesion" as one inline function, so the engine can run it
// in a fused loop (detection, kinematics, law and Newton's third law per
// contact, no intermediate ContactBatch and no virtual call per contact).
// The formulas and the order of every floating-point operation are those of
// HertzMindlin (hertz_mindlin.cpp) and TangentialHistory
// (tangential_history.cpp); HertzMindlin takes its constants from the same
// struct, so in a portable build (SINTERBED_DEM_NATIVE=OFF, no fused
// multiply-adds) both paths give the same contact force bit for bit. With
// -march=native (the default) the compiler may fuse the two call sites'
// products differently, and the fused loop's kinematics and torques differ
// at rounding level anyway: the paths agree to rounding (tested in
// tests/dem/test_fused_kernel.cpp).
#pragma once
#include "sinterbed/dem/contact/contact_law.hpp"
#include "sinterbed/dem/contact/history_rotation.hpp"
#include "sinterbed/dem/contact/restitution.hpp"

#include <cmath>

namespace sinterbed::dem {

struct HertzHistoryCoefficients {
    double E = 0;          ///< E*
    double G = 0;          ///< G*
    double damp = 0;       ///< -2 sqrt(5/6) beta
    double shearRatio = 0; ///< sqrt(4 G*/E*) = sqrt(St/Sn)
    double mu = 0;         ///< Coulomb friction

    static HertzHistoryCoefficients of(const PairProperties& p)
    {
        HertzHistoryCoefficients c;
        c.E = p.youngsEff;
        c.G = p.shearEff;
        c.damp = -2.0 * std::sqrt(5.0 / 6.0) * dampingRatioFromRestitution(p.restitution);
        c.shearRatio = std::sqrt(4.0 * p.shearEff / p.youngsEff);
        c.mu = p.friction;
        return c;
    }
};

/// sqrt(Sn m*) of the normal damping, Sn = 2 E* sqrt(R* delta).
inline double hertzDampingRoot(const HertzHistoryCoefficients& c, double sqrtRd, double mEff)
{
    return std::sqrt(2.0 * c.E * sqrtRd * mEff);
}

/// One contact: overlap delta, sqrt(R* delta) and sqrt(Sn m*) (computed
/// beforehand, so that a loop over contacts can take its square roots off each
/// contact's critical path; hertzDampingRoot), normal approach speed vn,
/// tangential relative velocity vt, unit normal n, spring history h[0..2]
/// (updated). Returns the force on i: -Fn n + Ft.
inline __attribute__((always_inline)) Vec3 hertzHistoryForceAt(const HertzHistoryCoefficients& c, double delta,
                                                               double sqrtRd, double dampingRoot, double vn,
                                                               const Vec3& vt, const Vec3& n, double* h, double dt)
{
    if (delta <= 0.0) {
        h[0] = h[1] = h[2] = 0.0;
        return (0.0 - 0.0) * n + Vec3::Zero();
    }
    // normal (HertzMindlin::apply)
    const double Sn = 2.0 * c.E * sqrtRd;
    const double St = 8.0 * c.G * sqrtRd;
    const double kn = (2.0 / 3.0) * Sn;
    const double gn = c.damp * dampingRoot;
    const double kt = St;
    const double gt = c.shearRatio * gn;
    const double fn = kn * delta + gn * vn;
    // tangential (TangentialHistory::apply)
    const Vec3 ft = tangentialSpringForce(kt, gt, c.mu, fn, vt, n, h, dt);
    // Newton pass of the generic path: F = (fadh - fn) n + ft with fadh = 0
    return (0.0 - fn) * n + ft;
}

/// The same with R*: sqrt(R* delta) taken here (HertzMindlin::apply's order).
inline __attribute__((always_inline)) Vec3 hertzHistoryForce(const HertzHistoryCoefficients& c, double delta,
                                                             double rEff, double mEff, double vn, const Vec3& vt,
                                                             const Vec3& n, double* h, double dt)
{
    const double sqrtRd = delta > 0.0 ? std::sqrt(rEff * delta) : 0.0;
    return hertzHistoryForceAt(c, delta, sqrtRd, hertzDampingRoot(c, sqrtRd, mEff), vn, vt, n, h, dt);
}

} // namespace sinterbed::dem
