// A rounded solid: the Minkowski sum of a convex polyhedral core and a ball of
// the rounding radius r. Its mass properties are exact (to rounding), from the
// body's partition into the core, a slab of thickness r over each face, a
// cylinder wedge along each edge (its angle the exterior dihedral angle) and a
// ball sector at each corner (its solid angle the corner's normal cone):
//   V = V0 + S0 r + M0 r^2 + 4/3 pi r^3,  S = S0 + 2 M0 r + 4 pi r^2,
// with M0 = 1/2 sum_edges L phi (Steiner's formula), and the second moment
// summed piece by piece in closed form (docs/theory/granule-shapes.md).
//
// The body is scaled so that its equal-volume diameter is the size drawn from
// the sieve table: a sieve class then keeps its mass, and the size is the one
// the drag's d (with the sphericity) expects. The sieve aperture a body passes is
// closer to its intermediate extent, which each solid reports beside it.
#pragma once
#include "sinterbed/dem/shape/convex_core.hpp"
#include "sinterbed/dem/shape/convex_hull.hpp"
#include "sinterbed/dem/shape/shape_spec.hpp"

namespace sinterbed::dem {

/// Volume, surface and second moment of a rounded solid of uniform unit density.
struct RoundedMassProperties {
    double volume = 0;
    double surface = 0;
    Vec3 centroid = Vec3::Zero();
    /// Integral of (x - c)(x - c)^T over the body (m^5).
    Eigen::Matrix3d secondMoment = Eigen::Matrix3d::Zero();
    /// The inertia tensor per unit density about the centroid: tr(M) I - M.
    Eigen::Matrix3d inertiaPerDensity() const
    {
        return secondMoment.trace() * Eigen::Matrix3d::Identity() - secondMoment;
    }
};

/// The exact mass properties of `core` swept by a ball of radius `rounding` (>= 0).
RoundedMassProperties roundedMassProperties(const HullMesh& core, double rounding);

/// One granule shape at equal-volume diameter 1 (every length scales with the size d:
/// volume d^3, inertia per mass d^2). The core is in its principal frame, centroid at the
/// origin.
struct RoundedSolid {
    ShapeKind kind = ShapeKind::Sphere;
    HullMesh hull;            ///< the core (empty for a sphere)
    ConvexCore core;          ///< the hull's vertices (one point for a sphere)
    double rounding = 0.5;    ///< rounding radius (a sphere's is its radius, 1/2)
    double volume = 0;        ///< pi / 6 by construction
    double surface = 0;
    Vec3 principalInertiaPerMass = Vec3::Zero(); ///< principal moments over the mass, ascending
    double boundingRadius = 0.5; ///< of the ball about the centroid that holds the body
    double sphericity = 1;       ///< surface of the equal-volume sphere over the surface
    Vec3 extents = Vec3::Ones(); ///< the body's widths along its principal axes, descending
    int corners = 0;             ///< the core's vertices (0 for a sphere)
};

/// The shape of a validated spec, at equal-volume diameter 1.
RoundedSolid makeRoundedSolid(const ShapeSpec& spec);

} // namespace sinterbed::dem
