// What a bed of shaped granules is made of and how its granules lie: their
// sphericity (by number and by volume), and the order of their long and short
// axes. A granule's long axis is its principal axis of least moment of inertia
// and its short axis that of the largest; a body whose two moments there are
// equal (a cube, a sphere, the square face of a prism) has no such axis.
//
// Order of unit axes u_i: the tensor Q = <3/2 u u^T - 1/2 I>. Its largest
// eigenvalue S is the nematic order (0 for axes spread evenly over all
// directions, 1 for axes all parallel) and its eigenvector the director; Q_zz =
// <P2(cos theta)> against the vertical (1: all vertical, -1/2: all horizontal,
// 0: either random or at the magic angle 54.7 deg).
#pragma once
#include "sinterbed/dem/io/bed_file.hpp"

namespace sinterbed::dem {

struct AxisOrder {
    bool defined = false;   ///< some granule of the bed has this axis (else the rest is NaN)
    std::size_t granules = 0; ///< those that have it
    double nematicOrder = NAN;
    double directorTiltDeg = NAN; ///< the director's angle from the vertical, 0-90 deg
    double verticalP2 = NAN;
};

struct ShapeStatistics {
    std::size_t granules = 0;
    double sphericityByNumber = NAN, sphericityByVolume = NAN, sphericityMin = NAN, sphericityMax = NAN;
    AxisOrder longAxis, shortAxis;
};

/// The unit axes' order tensor statistics (see above); `defined` false for no axes.
AxisOrder axisOrder(const std::vector<Vec3>& axes);

/// The statistics of a shaped bed (orientation and shapes given); throws DemError for a bed of
/// spheres, which has no orientation.
ShapeStatistics shapeStatistics(const StoredBed& bed);

} // namespace sinterbed::dem
