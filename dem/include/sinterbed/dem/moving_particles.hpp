// What is still moving when a settle ends on max_time: how many particles are
// faster than the settle's max_speed, their sizes, their share of the bed's
// mass and how many of them are falling. In a full size distribution these are
// free fines percolating down through a skeleton that is already at rest
// (dem/README.md, "Fines still falling when the bed has come to rest"); a bed
// that has not come to rest shows large particles and no preferred direction.
#pragma once
#include "sinterbed/dem/particles.hpp"

#include <cstddef>

namespace sinterbed::dem {

struct MovingParticles {
    std::size_t count = 0;      ///< particles with |v| >= speed
    double massFraction = 0;    ///< their mass over the bed's
    double minRadius = 0, maxRadius = 0; ///< m (0 when count = 0); a shaped granule's equal-volume radius
    std::size_t falling = 0;    ///< of them, v_z < -|v| / 2 (within 60 degrees of straight down)
};

MovingParticles movingParticles(const ParticleStore& p, double speed);

} // namespace sinterbed::dem
