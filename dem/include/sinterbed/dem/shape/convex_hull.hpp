// The convex hull of a point set as a closed triangle mesh, for the cores of
// rounded solids. Points inside the hull or on its faces are dropped, so every
// vertex of the mesh is a corner of the body.
#pragma once
#include "sinterbed/dem/types.hpp"

#include <array>
#include <string>
#include <vector>

namespace sinterbed::dem {

struct HullMesh {
    std::vector<Vec3> vertices;
    /// Vertex indices, counter-clockwise seen from outside (the normal points out).
    std::vector<std::array<int, 3>> triangles;
};

/// The hull of `points`. Fewer than 4 points, or points that lie in one plane (within 1e-9 of
/// their spread), throw RecipeError naming `field`.
HullMesh convexHull(const std::vector<Vec3>& points, const std::string& field);

} // namespace sinterbed::dem
