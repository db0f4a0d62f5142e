// The core of a rounded convex granule: a convex polytope (given by its
// vertices in the body frame; one vertex for a sphere, two for a capsule) that a
// sphere of the rounding radius sweeps. Two rounded bodies touch where the
// distance between their cores is below the sum of their rounding radii; the
// overlap is that sum minus the distance, along the normal between the cores'
// closest points. The distance comes from GJK (Gilbert, Johnson & Keerthi
// 1988), the simplex's nearest point found by its Voronoi regions (Ericson,
// Real-Time Collision Detection, 2005, sections 5.1 and 9.5).
#pragma once
#include "sinterbed/dem/types.hpp"

#include <array>
#include <cstdint>
#include <vector>

namespace sinterbed::dem {

using Quat = Eigen::Quaterniond;

/// A convex core in its body frame: the vertices of its convex hull (interior
/// points are allowed and never chosen as support points).
struct ConvexCore {
    std::vector<Vec3> vertices;
};

/// Where a body is: its reference point and its orientation (body to world).
struct Placement {
    Vec3 position = Vec3::Zero();
    Quat orientation = Quat::Identity();
    double scale = 1.0; ///< the core's vertices are multiplied by it (a size drawn for a unit shape)
};

/// The core's farthest point in world direction `dir` (any length > 0).
Vec3 supportPoint(const ConvexCore& core, const Placement& at, const Vec3& dir);

/// A placed core with its turn as matrices, taken once: each support point then costs a matrix
/// product each way instead of two quaternion rotations, and a body met by several neighbours
/// is turned once for all of them.
struct OrientedCore {
    const std::vector<Vec3>* vertices = nullptr;
    Eigen::Matrix3d toWorld;  ///< orientation times scale
    Eigen::Matrix3d toBody;   ///< orientation transposed (a direction's length does not matter)
    Vec3 position;
    OrientedCore(const ConvexCore& c, const Placement& at)
        : vertices(&c.vertices), toWorld(at.orientation.toRotationMatrix() * at.scale),
          toBody(at.orientation.toRotationMatrix().transpose()), position(at.position)
    {
    }
    /// The index of the vertex farthest in world direction `dir` (any length > 0).
    std::size_t supportIndex(const Vec3& dir) const
    {
        const Vec3 local = toBody * dir;
        const std::vector<Vec3>& v = *vertices;
        std::size_t best = 0;
        double bestDot = v[0].dot(local);
        for (std::size_t k = 1; k < v.size(); ++k) {
            const double d = v[k].dot(local);
            if (d > bestDot) {
                bestDot = d;
                best = k;
            }
        }
        return best;
    }
    /// Vertex k in the world.
    Vec3 vertex(std::size_t k) const { return position + toWorld * (*vertices)[k]; }
    /// The farthest point in world direction `dir` (any length > 0).
    Vec3 support(const Vec3& dir) const { return vertex(supportIndex(dir)); }
};

/// The vertices (of A and of B) behind the final simplex of a pair's last distance search. A
/// pair's closest features change little from one step to the next, so a search that starts
/// from them again ends in one or two support points instead of building the simplex anew.
struct SimplexCache {
    int size = 0;                       ///< 0: none (start from the direction given)
    std::array<std::uint32_t, 3> a{}, b{}; ///< vertex indices in A and in B
};

/// The closest points of two cores.
struct CoreDistance {
    bool intersecting = false; ///< the cores themselves overlap (then the rest is not set)
    double distance = 0;       ///< between the cores (m), >= 0
    Vec3 pointA = Vec3::Zero(), pointB = Vec3::Zero(); ///< closest points (world)
    Vec3 normal = Vec3::UnitZ(); ///< unit, from A towards B
    int iterations = 0;
};

/// GJK distance between two placed cores. Converged when the next support point
/// brings the Minkowski difference's closest point no nearer than `relTol` of its
/// squared distance (so the distance is exact to about relTol / 2). The search starts
/// along `start` (from a towards b; zero: the line of centres): the normal a pair had
/// one step before is within a few support points of its answer now.
CoreDistance coreDistance(const ConvexCore& a, const Placement& pa, const ConvexCore& b, const Placement& pb,
                          double relTol = 1e-13);
/// With a cache, the search starts from the simplex it holds (when it has one) and leaves the
/// final simplex in it (none when the cores intersect).
CoreDistance coreDistance(const OrientedCore& a, const OrientedCore& b, double relTol = 1e-13,
                          const Vec3& start = Vec3::Zero(), SimplexCache* cache = nullptr);

/// Two rounded bodies (cores swept by spheres of radius ra and rb): whether they touch,
/// the overlap ra + rb - distance (> 0 when they do), the normal from a towards b and
/// the contact point, midway through the overlap along the normal.
struct RoundedContact {
    bool touching = false;
    bool coresIntersect = false; ///< deeper than the rounding: no overlap is defined here
    double overlap = 0;
    Vec3 normal = Vec3::UnitZ();
    Vec3 point = Vec3::Zero();
};
RoundedContact roundedContact(const ConvexCore& a, const Placement& pa, double ra, const ConvexCore& b,
                              const Placement& pb, double rb);
RoundedContact roundedContact(const OrientedCore& a, double ra, const OrientedCore& b, double rb,
                              const Vec3& start = Vec3::Zero(), SimplexCache* cache = nullptr);

/// The gap between two rounded bodies along the unit axis n (from a towards b): the
/// distance between their supporting planes there, a lower bound on their true distance.
inline double gapAlong(const OrientedCore& a, double ra, const OrientedCore& b, double rb, const Vec3& n)
{
    return (b.support(-n) - a.support(n)).dot(n) - ra - rb;
}

} // namespace sinterbed::dem
