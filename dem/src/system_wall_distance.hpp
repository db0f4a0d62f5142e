// DemSystem::wallDistance, the plane and cylinder walls' distance without a
// virtual call, for the fused force loop and the list build's wall flags.
#pragma once
#include "sinterbed/dem/system.hpp"

#include <cmath>

namespace sinterbed::dem {

inline double DemSystem::wallDistance(std::size_t w, const Vec3& x, Vec3& n) const
{
    // The same arithmetic as PlaneWall::distance and CylinderWall::distance.
    const WallGeom& g = wallGeom_[w];
    if (g.kind == 0) {
        n = g.towards;
        return (x - g.point).dot(g.inward);
    }
    if (g.kind == 1) {
        const double dx = x.x() - g.cx, dy = x.y() - g.cy;
        const double rho = std::sqrt(dx * dx + dy * dy);
        const double inv = 1.0 / rho;
        if (rho > 0.0) n = Vec3(dx * inv, dy * inv, 0.0);
        else n = Vec3(1.0, 0.0, 0.0);
        return g.radius - rho;
    }
    return walls[w]->distance(x, n);
}

} // namespace sinterbed::dem
