#include "sinterbed/dem/moving_particles.hpp"

#include <algorithm>

namespace sinterbed::dem {

MovingParticles movingParticles(const ParticleStore& p, double speed)
{
    MovingParticles m;
    double movingMass = 0, totalMass = 0;
    // a shaped granule's radius is its bounding ball's; the one a size is read as, its equal-volume
    const std::vector<double> radius = p.equalVolumeRadii();
    for (std::size_t i = 0; i < p.size(); ++i) {
        totalMass += p.mass[i];
        const double s = p.v[i].norm();
        if (!(s >= speed)) continue;
        m.minRadius = m.count == 0 ? radius[i] : std::min(m.minRadius, radius[i]);
        m.maxRadius = std::max(m.maxRadius, radius[i]);
        ++m.count;
        movingMass += p.mass[i];
        if (p.v[i].z() < -0.5 * s) ++m.falling;
    }
    m.massFraction = totalMass > 0 ? movingMass / totalMass : 0;
    return m;
}

} // namespace sinterbed::dem
