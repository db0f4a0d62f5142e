// The points through which the flow deposits each particle's volume on the mesh,
// every point the same share of it. A sphere's are equal-volume points of its
// ball: S shells at the radii that halve each shell's volume, K Fibonacci
// directions per shell, turned by the golden angle from shell to shell. A shaped
// granule's are points spread through its true body (a low-discrepancy sequence
// over its rounded core), turned by its orientation and scaled by its size, so a
// cell sees the shape and not the equal-volume sphere. Plain C++: the OpenFOAM
// function object holds one.
#pragma once

#include "sinterbed/cfd/particle_bed.hpp"

#include <array>
#include <vector>

namespace sinterbed::coupling {

class ParticleSamples {
public:
    /// About `perParticle` points for spheres (the shells and directions that fit it), exactly
    /// that many for a shaped bed. Throws std::runtime_error for perParticle below 1.
    ParticleSamples(const ParticleBed& bed, int perParticle);

    int perParticle() const { return count_; }
    /// Point k (< perParticle()) of particle i of `bed` (the bed given to the constructor, or
    /// the same particles moved and turned), in m.
    std::array<double, 3> point(const ParticleBed& bed, std::size_t i, int k) const;
    /// The sphericity of particle i: its body's, or 1 for a bed of spheres.
    double sphericity(const ParticleBed& bed, std::size_t i) const;

private:
    int count_ = 0;
    std::vector<std::array<double, 3>> ball_;                 // unit ball, for spheres
    std::vector<std::vector<std::array<double, 3>>> bodies_; // per material, at unit equal-volume diameter
};

} // namespace sinterbed::coupling
