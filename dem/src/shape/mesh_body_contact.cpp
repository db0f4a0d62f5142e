#include "mesh_body_contact.hpp"

namespace sinterbed::dem {

MeshBodyContact meshBodyContact(const OrientedCore& core, double ra, const Vec3& centre, double boundingRadius,
                                double reach, const MeshWall& mesh, std::vector<std::size_t>& scratch)
{
    MeshBodyContact best;
    scratch.clear();
    mesh.facetsNear(centre, boundingRadius + reach, scratch);
    ConvexCore facet{{Vec3::Zero(), Vec3::Zero(), Vec3::Zero()}};
    const OrientedCore flat(facet, Placement{});
    for (const std::size_t f : scratch) {
        const Triangle& t = mesh.facet(f);
        for (int k = 0; k < 3; ++k) facet.vertices[k] = t[k];
        // GJK starts along the line from the centre to the facet's nearest point.
        const RoundedContact c = roundedContact(core, ra, flat, 0.0, closestPointOnTriangle(centre, t[0], t[1], t[2]) - centre);
        if (c.coresIntersect) {
            best.near = best.coresIntersect = true;
            return best;
        }
        if (c.overlap <= -reach || (best.near && c.overlap <= best.overlap)) continue;
        best.near = true;
        best.overlap = c.overlap;
        best.normal = c.normal;
        best.point = c.point;
        // One-sided (a closed solid, normals out): the body must lie on the normal's side.
        best.behind = mesh.sides() == MeshWall::Sides::NormalSide && c.normal.dot(mesh.facetNormal(f)) > 0.0;
    }
    return best;
}

} // namespace sinterbed::dem
