// A triangle mesh of a rounded body's surface, for drawing it (ParaView). The
// directions of a subdivided icosahedron are mapped through the body's support
// function, n -> s_core(n) + r n: every mesh vertex lies on the true surface,
// at the point whose outward normal is n, and the triangles of the direction
// sphere become the body's faces (flat faces, edge cylinders and corner balls
// all covered). The mesh is convex and inscribed, so its volume is a little
// below the body's, the less the finer the subdivision.
#pragma once
#include "sinterbed/dem/shape/convex_core.hpp"

#include <array>
#include <vector>

namespace sinterbed::dem {

struct SurfaceMesh {
    std::vector<Vec3> vertices;
    std::vector<Vec3> normals;                        ///< outward unit normal at each vertex
    std::vector<std::array<std::uint32_t, 3>> triangles; ///< counter-clockwise seen from outside
};

/// Unit directions of an icosahedron whose faces are each split into 4^subdivisions
/// (12, 42, 162, 642 vertices for 0-3), with its triangles. Throws DemError for
/// subdivisions outside 0-5.
SurfaceMesh icosphere(int subdivisions);

/// The surface of `core` swept by a ball of `rounding`, in the core's frame, meshed on
/// the directions of icosphere(subdivisions).
SurfaceMesh roundedSurface(const ConvexCore& core, double rounding, int subdivisions);

/// The volume a closed, outward-oriented triangle mesh encloses (divergence theorem).
double enclosedVolume(const SurfaceMesh& mesh);

} // namespace sinterbed::dem
