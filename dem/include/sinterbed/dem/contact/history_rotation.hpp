// The tangential spring's turn with the contact normal, shared by the generic
// tangential-history law and the fused Hertz kernel (one arithmetic for both).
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

} // namespace sinterbed::dem
