// Points spread evenly through a rounded body, each standing for the same share
// of its volume: what the flow deposits on its mesh so that a cell sees the
// granule's true shape and not its equal-volume sphere. The points are the
// first of a Halton sequence (bases 2, 3, 5) over the cube around the body's
// bounding ball that fall inside the body (a core distance within the
// rounding), so their count is exact and their mean and second moment tend to
// the body's own as the count grows (a low-discrepancy sequence: the error
// falls nearly as 1/count, against 1/sqrt(count) for random points).
#pragma once
#include "sinterbed/dem/shape/convex_core.hpp"

#include <vector>

namespace sinterbed::dem {

/// `count` (>= 1) points inside `core` swept by `rounding`, in the core's frame. The body
/// must lie inside the ball of `boundingRadius` about the origin. Throws DemError for a
/// count below 1, a rounding or bounding radius that is not positive, or a body the
/// sequence does not meet (one outside that ball).
std::vector<Vec3> bodySamples(const ConvexCore& core, double rounding, double boundingRadius, int count);

} // namespace sinterbed::dem
