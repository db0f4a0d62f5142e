// The hull by CGAL's quickhull on exact predicates, so nearly coplanar corners
// (a cube's faces, a prism's caps) never produce a folded or missing face.
// Degenerate sets are refused before CGAL sees them: it would return a polygon
// or a segment, not a solid.
#include "sinterbed/dem/shape/convex_hull.hpp"

#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Surface_mesh.h>
#include <CGAL/convex_hull_3.h>
#include <fmt/format.h>

#include <algorithm>
#include <map>

namespace sinterbed::dem {

namespace {
using Kernel = CGAL::Exact_predicates_inexact_constructions_kernel;
using Mesh = CGAL::Surface_mesh<Kernel::Point_3>;

// The largest distance of a point from the line p0 p1 and from the plane p0 p1 p2, found
// by the farthest point each time: zero (relative to the spread) when the set is flat.
void rejectFlat(const std::vector<Vec3>& pts, const std::string& field)
{
    auto farthestBy = [&](auto&& measure) {
        std::size_t best = 0;
        double m = -1;
        for (std::size_t k = 0; k < pts.size(); ++k)
            if (const double d = measure(pts[k]); d > m) {
                m = d;
                best = k;
            }
        return std::pair{best, m};
    };
    const Vec3 p0 = pts[0];
    const auto [i1, spread] = farthestBy([&](const Vec3& q) { return (q - p0).norm(); });
    if (!(spread > 0))
        throw RecipeError(fmt::format("{}: all {} points coincide: a core needs at least 4 points that are "
                                      "not in one plane", field, pts.size()));
    const Vec3 e = (pts[i1] - p0) / spread;
    const auto [i2, offLine] = farthestBy([&](const Vec3& q) { return (q - p0).cross(e).norm(); });
    if (offLine <= 1e-9 * spread)
        throw RecipeError(fmt::format("{}: the {} points lie on one line: a core needs at least 4 points that "
                                      "are not in one plane", field, pts.size()));
    const Vec3 n = e.cross(pts[i2] - p0).normalized();
    const auto [i3, offPlane] = farthestBy([&](const Vec3& q) { return std::abs((q - p0).dot(n)); });
    (void)i3;
    if (offPlane <= 1e-9 * spread)
        throw RecipeError(fmt::format("{}: the {} points lie in one plane (the farthest is {:.3g} of their "
                                      "spread from it): a core needs at least 4 points that are not in one plane",
                                      field, pts.size(), offPlane / spread));
}
} // namespace

HullMesh convexHull(const std::vector<Vec3>& points, const std::string& field)
{
    if (points.size() < 4)
        throw RecipeError(fmt::format("{}: {} point(s): a core needs at least 4 points that are not in one plane",
                                      field, points.size()));
    for (std::size_t k = 0; k < points.size(); ++k)
        if (!points[k].allFinite())
            throw RecipeError(fmt::format("{}[{}]: ({}, {}, {}): every coordinate must be a finite number", field,
                                          k, points[k].x(), points[k].y(), points[k].z()));
    rejectFlat(points, field);
    std::vector<Kernel::Point_3> in;
    in.reserve(points.size());
    for (const Vec3& p : points) in.emplace_back(p.x(), p.y(), p.z());
    Mesh mesh;
    CGAL::convex_hull_3(in.begin(), in.end(), mesh);
    HullMesh out;
    std::map<Mesh::Vertex_index, int> index;
    for (Mesh::Vertex_index v : mesh.vertices()) {
        const auto& p = mesh.point(v);
        index[v] = static_cast<int>(out.vertices.size());
        out.vertices.emplace_back(p.x(), p.y(), p.z());
    }
    for (Mesh::Face_index f : mesh.faces()) {
        std::array<int, 3> t{};
        int k = 0;
        for (Mesh::Vertex_index v : mesh.vertices_around_face(mesh.halfedge(f))) {
            if (k == 3) throw DemError(fmt::format("{}: the hull has a face with more than 3 corners", field));
            t[k++] = index.at(v);
        }
        out.triangles.push_back(t);
    }
    return out;
}

} // namespace sinterbed::dem
