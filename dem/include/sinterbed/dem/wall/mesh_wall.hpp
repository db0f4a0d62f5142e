// A wall given as a triangle mesh (an STL file): an insert, a chute or a
// grid bar in the pot. Each particle sees the mesh's closest point as its one
// contact with this wall, found through an AABB tree (CGAL), so the cost per
// query grows with log(facets). Kept behind a pointer to an implementation so
// that CGAL's headers stay out of the engine's.
#pragma once
#include "sinterbed/dem/wall/wall.hpp"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace sinterbed::dem {

using Triangle = std::array<Vec3, 3>;

/// Facets read from an STL file (ASCII or binary), coordinates multiplied by
/// `scale` (the file's length unit in metres: 1e-3 for mm). Facets of zero area
/// are dropped and counted. Throws DemError naming the file when it cannot be
/// read, holds no facet or holds a non-finite coordinate.
struct StlMesh {
    std::vector<Triangle> facets;
    std::size_t degenerateDropped = 0;
};
StlMesh readStl(const std::string& path, double scale);

/// Whether any facet meets the axis-aligned box [lo, hi] (one pass over the facets, no search tree).
bool anyFacetMeetsBox(const std::vector<Triangle>& facets, const Vec3& lo, const Vec3& hi);
/// Corners of the axis-aligned box around all facets (none: lo > hi).
void facetBox(const std::vector<Triangle>& facets, Vec3& lo, Vec3& hi);

/// Writes facets as an ASCII STL file (tests, and a copy of a wall beside the bed for viewing).
void writeStlAscii(const std::string& path, const std::vector<Triangle>& facets, const std::string& name = "sinterbed");

class MeshWall final : public Wall {
public:
    /// Which side of the surface particles may be on.
    enum class Sides {
        Both,      ///< either side (a plate, an open surface): the distance is unsigned
        NormalSide ///< the side the facet normals point to (a closed solid whose normals point out)
    };
    MeshWall(std::uint16_t material, std::vector<Triangle> facets, Sides sides);
    ~MeshWall() override;
    std::string kind() const override { return "mesh"; }
    double distance(const Vec3& p, Vec3& towardsWall) const override;
    void bound(Vec3& lo, Vec3& hi) const override; ///< a mesh does not bound the domain
    std::string signature() const override { return signature_; } ///< facet count and a digest of the vertices
    /// The facets whose bounding boxes meet the ball (centre, radius), appended to `out`: a
    /// shaped granule's candidates (through the same tree; thread-safe, as distance is).
    void facetsNear(const Vec3& centre, double radius, std::vector<std::size_t>& out) const;
    const Triangle& facet(std::size_t f) const { return facets_[f]; }
    const Vec3& facetNormal(std::size_t f) const { return normals_[f]; }
    Sides sides() const { return sides_; }

private:
    struct Tree;
    std::vector<Triangle> facets_;
    std::vector<Vec3> normals_; ///< unit facet normals, (b - a) x (c - a) normalised
    Sides sides_;
    std::string signature_; ///< computed once: the facets do not change
    std::unique_ptr<Tree> tree_;
};

/// Closest point of triangle (a, b, c) to p, by Voronoi regions of its
/// vertices, edges and face (Ericson, Real-Time Collision Detection, 5.1.5).
/// A point of the face is a + v (b - a) + w (c - a), so a triangle in a
/// coordinate plane gives a closest point exactly in that plane.
Vec3 closestPointOnTriangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c);

} // namespace sinterbed::dem
