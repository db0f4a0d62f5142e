// A rounded granule against a mesh wall: the nearest of the facets around it, each taken as a
// flat core of no rounding, by the same GJK distance the granules' pairs use. Exact for any
// facet feature (face, edge or vertex of the mesh against face, edge or corner of the body),
// where a corner-by-corner test is exact only for walls convex on the particles' side.
#pragma once
#include "sinterbed/dem/shape/convex_core.hpp"
#include "sinterbed/dem/wall/mesh_wall.hpp"

#include <vector>

namespace sinterbed::dem {

struct MeshBodyContact {
    bool near = false;           ///< some facet lies within the reach of the body
    bool coresIntersect = false; ///< the core crosses a facet: deeper than the rounding
    bool behind = false;         ///< a one-sided mesh's nearest facet faces away from the body
    double overlap = 0;          ///< rounding minus the core's distance to the nearest facet
    Vec3 normal = Vec3::UnitZ(); ///< unit, from the body towards the mesh
    Vec3 point = Vec3::Zero();   ///< midway through the overlap along the normal
};

/// The body (its placed core, rounding `ra`, bounding ball of `boundingRadius` about `centre`)
/// against `mesh`, over the facets within the ball widened by `reach`. `scratch` holds the
/// candidates between calls.
MeshBodyContact meshBodyContact(const OrientedCore& core, double ra, const Vec3& centre, double boundingRadius,
                                double reach, const MeshWall& mesh, std::vector<std::size_t>& scratch);

} // namespace sinterbed::dem
