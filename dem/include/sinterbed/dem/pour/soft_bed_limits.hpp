// The blow-up limits and the list skin a pour of soft granules of sizes dmin to dmax needs.
// The run recipe's pack recipe takes them, and the comments it writes say why.
#pragma once
#include <algorithm>

namespace sinterbed::dem {

struct SoftBedLimits {
    /// checks.max_overlap_ratio: 5 smaller radii when the size ratio exceeds 10 (a fine caught in
    /// an impact between two coarse soft granules is squashed through by several of its radii),
    /// else 2.
    double maxOverlapRatio;
    /// checks.max_speed (m/s): 60 when the size ratio exceeds 25 (a squeezed fine is shot out fast
    /// when the coarse ones around it shift); 0, the engine's automatic limit, otherwise.
    double maxSpeed;
    /// neighbor.skin, in smallest diameters: 1.5 mm (a list rebuilt after 0.75 mm of travel),
    /// between 0.25 and 10 of them.
    double skinFraction;
};

inline SoftBedLimits softBedLimits(double dmin, double dmax)
{
    const double ratio = dmax / dmin;
    return {ratio > 10 ? 5.0 : 2.0, ratio > 25 ? 60.0 : 0.0, std::clamp(1.5e-3 / dmin, 0.25, 10.0)};
}

} // namespace sinterbed::dem
