#include "sinterbed/dem/wall/mesh_wall.hpp"

#include "sinterbed/dem/io/checksum.hpp"

#include <CGAL/AABB_traits.h>
#include <CGAL/AABB_tree.h>
#include <CGAL/AABB_triangle_primitive.h>
#include <CGAL/IO/STL.h>
#include <CGAL/intersections.h>
#include <CGAL/Simple_cartesian.h>
#include <fmt/format.h>

#include <cmath>
#include <fstream>
#include <limits>

namespace sinterbed::dem {

namespace {
using Kernel = CGAL::Simple_cartesian<double>;
using CgalTriangle = Kernel::Triangle_3;
using Primitive = CGAL::AABB_triangle_primitive<Kernel, std::vector<CgalTriangle>::const_iterator>;
using AabbTree = CGAL::AABB_tree<CGAL::AABB_traits<Kernel, Primitive>>;

Kernel::Point_3 toCgal(const Vec3& v) { return {v.x(), v.y(), v.z()}; }
} // namespace

struct MeshWall::Tree {
    std::vector<CgalTriangle> triangles;
    AabbTree tree;
};

StlMesh readStl(const std::string& path, double scale)
{
    std::ifstream in(path, std::ios::binary);
    if (!in) throw DemError(fmt::format("STL file {}: cannot be opened", path));
    std::vector<Kernel::Point_3> points;
    std::vector<std::array<std::size_t, 3>> faces;
    if (!CGAL::IO::read_STL(in, points, faces))
        throw DemError(fmt::format("STL file {}: not a readable ASCII or binary STL file (truncated or malformed)", path));
    if (faces.empty()) throw DemError(fmt::format("STL file {}: holds no facet (empty file?)", path));
    StlMesh mesh;
    mesh.facets.reserve(faces.size());
    for (std::size_t f = 0; f < faces.size(); ++f) {
        Triangle t;
        for (int k = 0; k < 3; ++k) {
            const std::size_t idx = faces[f][k];
            if (idx >= points.size()) throw DemError(fmt::format("STL file {}: facet {} refers to a missing vertex", path, f));
            const Kernel::Point_3& q = points[idx];
            t[k] = scale * Vec3(q.x(), q.y(), q.z());
            if (!t[k].allFinite())
                throw DemError(fmt::format("STL file {}: facet {} has a non-finite coordinate", path, f));
        }
        // Zero area (repeated or collinear vertices, common in exported meshes): no normal, no contact.
        if ((t[1] - t[0]).cross(t[2] - t[0]).squaredNorm() == 0.0) {
            ++mesh.degenerateDropped;
            continue;
        }
        mesh.facets.push_back(t);
    }
    if (mesh.facets.empty())
        throw DemError(fmt::format("STL file {}: all {} facets have zero area", path, faces.size()));
    return mesh;
}

void writeStlAscii(const std::string& path, const std::vector<Triangle>& facets, const std::string& name)
{
    std::ofstream out(path);
    if (!out) throw DemError(fmt::format("cannot write STL file {}", path));
    out << "solid " << name << '\n';
    for (const Triangle& t : facets) {
        const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
        out << fmt::format("  facet normal {:.17g} {:.17g} {:.17g}\n    outer loop\n", n.x(), n.y(), n.z());
        for (const Vec3& v : t) out << fmt::format("      vertex {:.17g} {:.17g} {:.17g}\n", v.x(), v.y(), v.z());
        out << "    endloop\n  endfacet\n";
    }
    out << "endsolid " << name << '\n';
    if (!out) throw DemError(fmt::format("cannot write STL file {}", path));
}

Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c)
{
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0) return a;
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3) return b;
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6) return c;
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0) return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
    const double denom = 1.0 / (va + vb + vc);
    return a + (vb * denom) * ab + (vc * denom) * ac;
}

MeshWall::MeshWall(std::uint16_t material, std::vector<Triangle> facets, Sides sides)
    : Wall(material), facets_(std::move(facets)), sides_(sides), tree_(std::make_unique<Tree>())
{
    if (facets_.empty()) throw DemError("mesh wall: no facets");
    normals_.reserve(facets_.size());
    tree_->triangles.reserve(facets_.size());
    // FNV-1a over the vertices' bytes: any edit of the file (a moved vertex) changes the signature.
    static_assert(sizeof(Triangle) == 9 * sizeof(double), "a facet is nine contiguous doubles");
    Checksum digest;
    for (const Triangle& t : facets_) {
        digest.addBytes(t.data(), sizeof t);
        const Vec3 n = (t[1] - t[0]).cross(t[2] - t[0]);
        if (n.squaredNorm() == 0.0) throw DemError("mesh wall: a facet has zero area");
        normals_.push_back(n.normalized());
        tree_->triangles.emplace_back(toCgal(t[0]), toCgal(t[1]), toCgal(t[2]));
    }
    tree_->tree.insert(tree_->triangles.begin(), tree_->triangles.end());
    // Built here, not lazily at the first query: queries then only read the
    // tree, so the force pass's threads may share it.
    tree_->tree.build();
    tree_->tree.accelerate_distance_queries();
    signature_ = fmt::format("mesh material {} facets {} sides {} digest {:016x}", material, facets_.size(),
                             sides_ == Sides::Both ? "both" : "normal-side", digest.h);
}

MeshWall::~MeshWall() = default;

double MeshWall::distance(const Vec3& p, Vec3& towardsWall) const
{
    // The tree finds the nearest facet; the point on it is recomputed in
    // double from the facet's own vertices (closestPointOnTriangle).
    const auto hit = tree_->tree.closest_point_and_primitive(toCgal(p));
    const std::size_t f = static_cast<std::size_t>(hit.second - tree_->triangles.cbegin());
    const Triangle& t = facets_[f];
    const Vec3 v = closestPointOnTriangle(p, t[0], t[1], t[2]) - p;
    const double len = v.norm();
    const Vec3& nf = normals_[f];
    const bool behind = sides_ == Sides::NormalSide && v.dot(nf) > 0.0; // p on the back side of its facet
    if (len == 0.0) {
        towardsWall = -nf;
        return 0.0;
    }
    if (behind) {
        towardsWall = -v / len; // pushed back through the surface, towards the normal side
        return -len;
    }
    towardsWall = v / len;
    return len;
}

void MeshWall::bound(Vec3&, Vec3&) const {}

void MeshWall::facetsNear(const Vec3& centre, double radius, std::vector<std::size_t>& out) const
{
    const Vec3 lo = centre - Vec3::Constant(radius), hi = centre + Vec3::Constant(radius);
    std::vector<AabbTree::Primitive_id> hits;
    tree_->tree.all_intersected_primitives(Kernel::Iso_cuboid_3(toCgal(lo), toCgal(hi)), std::back_inserter(hits));
    for (const auto& h : hits) out.push_back(static_cast<std::size_t>(h - tree_->triangles.cbegin()));
}

bool anyFacetMeetsBox(const std::vector<Triangle>& facets, const Vec3& lo, const Vec3& hi)
{
    const CGAL::Bbox_3 box(lo.x(), lo.y(), lo.z(), hi.x(), hi.y(), hi.z());
    for (const Triangle& t : facets)
        if (CGAL::do_intersect(CgalTriangle(toCgal(t[0]), toCgal(t[1]), toCgal(t[2])), box)) return true;
    return false;
}

void facetBox(const std::vector<Triangle>& facets, Vec3& lo, Vec3& hi)
{
    lo = Vec3::Constant(std::numeric_limits<double>::infinity());
    hi = -lo;
    for (const Triangle& t : facets)
        for (const Vec3& v : t) {
            lo = lo.cwiseMin(v);
            hi = hi.cwiseMax(v);
        }
}

} // namespace sinterbed::dem
