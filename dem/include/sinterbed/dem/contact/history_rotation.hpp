// The tangential spring's turn with the contact normal and its Coulomb-capped
// force, shared by the generic tangential-history law and the fused kernels
// (one arithmetic for all).
#pragma once
#include "sinterbed/dem/types.hpp"

#include <cmath>

namespace sinterbed::dem {

/// The tangential spring xi turned into the plane normal to n, its length kept
/// (Luding 2008): xi <- (xi - (xi.n) n) * sqrt(|xi|^2 / |xi - (xi.n) n|^2).
/// Between two steps the normal turns by a tiny angle, so r = (xi.n)^2 / |xi|^2
/// is tiny and the factor 1 / sqrt(1 - r) = 1 + r/2 + 3r^2/8 + 5r^3/16 + ...
/// is summed to double precision (the next term, 35r^4/128, is below 3e-17
/// for r < 1e-4) instead of a square root and a division on the contact's
/// critical path; 1 / |xi|^2 does not depend on n, so it is computed early.
inline __attribute__((always_inline)) void rotateHistory(Vec3& xi, const Vec3& n)
{
    const double len2 = xi.squaredNorm();
    if (len2 > 0.0) {
        const double p = xi.dot(n);
        const double r = p * p * (1.0 / len2);
        xi -= p * n;
        if (r < 1e-4) {
            xi *= 1.0 + r * (0.5 + r * (0.375 + r * 0.3125));
        } else {
            const double l2 = xi.squaredNorm();
            if (l2 > 0.0) xi *= std::sqrt(len2 / l2);
        }
    }
}

/// One step of the tangential spring h[0..2] (turned onto the plane normal to n, then
/// extended by vt dt) and its force: Ft = -kt xi - gt vt while |kt xi| <= mu |Fn|;
/// past it the spring is cut back to the Coulomb limit and Ft = -kt xi (no damping).
inline __attribute__((always_inline)) Vec3 tangentialSpringForce(double kt, double gt, double mu, double fn,
                                                                 const Vec3& vt, const Vec3& n, double* h, double dt)
{
    Vec3 xi(h[0], h[1], h[2]);
    rotateHistory(xi, n);
    xi += vt * dt;
    const double elastic2 = kt * kt * xi.squaredNorm();
    const double limit = mu * std::abs(fn);
    Vec3 ft;
    if (elastic2 > limit * limit) {
        xi *= limit / std::sqrt(elastic2);
        ft = -kt * xi;
    } else {
        ft = -kt * xi - gt * vt;
    }
    h[0] = xi.x();
    h[1] = xi.y();
    h[2] = xi.z();
    return ft;
}

} // namespace sinterbed::dem
