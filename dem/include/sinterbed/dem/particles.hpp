// Particle state as a structure of arrays: each field is one contiguous array,
// so the force loop streams only the fields it reads.
#pragma once
#include "sinterbed/dem/types.hpp"

#include <vector>

namespace sinterbed::dem {

struct ParticleStore {
    std::vector<std::uint32_t> id;       ///< stable identity (insertion order), survives re-sorting
    std::vector<std::uint16_t> material; ///< index into the material table
    std::vector<double> radius;          ///< m (sphere radius; bounding radius for other shapes)
    std::vector<double> mass;            ///< kg
    std::vector<double> invMass;         ///< 1/kg (0 = fixed particle)
    std::vector<double> invInertia;      ///< 1/(kg m2), scalar for spheres (0 = rotation locked)
    std::vector<double> liquid;          ///< m3 of free surface liquid (capillary bridges)
    std::vector<Vec3> x, v, w;           ///< position, velocity, angular velocity
    std::vector<Vec3> f, t;              ///< force and torque of the current step
    std::vector<Vec3> xAtBuild;          ///< position when the neighbour list was built
    /// Force from outside the DEM (the gas drag of two-way coupling), N, held
    /// constant until changed; empty (the default) means none. Not checkpointed:
    /// the coupling sets it again before each advance.
    std::vector<Vec3> fExt;
    /// Shaped granules (rounded solids), empty when every particle is a sphere. A shaped
    /// particle's radius is its bounding radius (the neighbour search's), its rotation is a
    /// rigid body's: the orientation (principal frame to world), the principal moments of
    /// inertia and its core's scale (its equal-volume diameter). Spheres in a bed of shapes
    /// carry these too (identity, three equal moments, 2 r).
    std::vector<Eigen::Quaterniond> orientation;
    std::vector<Vec3> principalInertia; ///< kg m2
    std::vector<double> scale;          ///< m
    bool oriented() const { return !orientation.empty(); }
    /// Each particle's equal-volume radius: its radius, or half its core's scale when shaped
    /// (what the bed's readers take it as).
    std::vector<double> equalVolumeRadii() const;
    /// The orientations as w, x, y, z per particle (empty for spheres).
    std::vector<double> orientationComponents() const;

    std::size_t size() const { return id.size(); }

    std::size_t add(std::uint32_t pid, std::uint16_t mat, double r, double m, double inertia,
                    const Vec3& pos, const Vec3& vel, double liq = 0.0);

    /// Reorder every field: new index k takes old index order[k] (a shorter
    /// order keeps only the particles it names).
    void permute(const std::vector<std::uint32_t>& order);

    /// Buffers for permute that the caller keeps from one call to the next: each
    /// field is gathered into one and swapped with it, so repeated sorts (every
    /// list rebuild) reuse memory instead of asking the system for fresh pages.
    struct PermuteScratch {
        std::vector<std::uint32_t> u32;
        std::vector<std::uint16_t> u16;
        std::vector<double> f64;
        std::vector<Vec3> vec;
        std::vector<Eigen::Quaterniond> quat;
        std::size_t memoryBytes() const
        {
            return u32.capacity() * sizeof(u32[0]) + u16.capacity() * sizeof(u16[0]) + f64.capacity() * sizeof(f64[0]) +
                   vec.capacity() * sizeof(Vec3) + quat.capacity() * sizeof(Eigen::Quaterniond);
        }
    };
    /// threads > 1: the copies are shared by that many OpenMP threads.
    void permute(const std::vector<std::uint32_t>& order, PermuteScratch& scratch, int threads = 1);
    void reserve(std::size_t n);
};

} // namespace sinterbed::dem
