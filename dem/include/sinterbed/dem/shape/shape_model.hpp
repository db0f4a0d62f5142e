// The shape layer: everything that depends on particle geometry (volume,
// inertia, contact detection) sits behind this interface. A contact is
// handed to the laws as normal, overlap, branch vectors and curvature radii,
// so a new shape (rounded polyhedra) plugs in here without touching the laws.
#pragma once
#include "sinterbed/dem/contact/contact_batch.hpp"
#include "sinterbed/dem/neighbor/neighbor_list.hpp"
#include "sinterbed/dem/particles.hpp"
#include "sinterbed/dem/wall/wall.hpp"

#include <memory>
#include <mutex>
#include <string>
#include <vector>

namespace sinterbed::dem {

struct RoundedSolid;

/// What the detector needs to know besides the particles.
struct DetectionTables {
    const double* reachOfInteraction = nullptr;            ///< per interaction
    const std::vector<std::unique_ptr<Wall>>* walls = nullptr;
    const std::vector<std::vector<std::uint16_t>>* wallInteraction = nullptr; ///< [wall][material]
    double* wallHistory = nullptr;                          ///< per particle x wall x stride
    std::uint8_t* wallActive = nullptr;                     ///< per particle x wall: in contact last pass
    const std::uint8_t* wallNear = nullptr;                 ///< per particle x wall: within reach + skin
    int stride = 0;
    /// Doubles of wall history per particle x wall: stride, or stride per core corner for
    /// shaped granules (each corner its own wall contact).
    int wallStride = 0;
};

class ShapeModel {
public:
    virtual ~ShapeModel() = default;
    virtual std::string name() const = 0;
    /// Whether particles carry an orientation (some material is not a sphere): then each one
    /// turns as a rigid body with its principal moments.
    virtual bool oriented() const { return false; }
    /// The shape of a material's granules at unit equal-volume diameter, or nullptr for
    /// spheres of the scalar formulas below.
    virtual const RoundedSolid* solid(std::uint16_t /*material*/) const { return nullptr; }
    /// Volume of a particle of characteristic radius r.
    virtual double volume(double r) const = 0;
    /// Outer surface area (the surface split of the free liquid puts a film on it).
    virtual double surface(double r) const = 0;
    /// Moment of inertia about an axis through the centre.
    virtual double inertia(double mass, double r) const = 0;
    /// Doubles this shape keeps in each pair slot's history after the laws' own (carried over
    /// rebuilds and checkpoints with them; antisymmetric: negated when the pair's order turns).
    virtual int pairHistorySize() const { return 0; }
    /// Append to b the pair contacts (within interaction reach) of rows [begin, end);
    /// slots that were active but are now out of reach are retired (history zeroed).
    virtual void detectPairs(const ParticleStore& p, NeighborList& nl, const DetectionTables& t,
                             std::uint32_t begin, std::uint32_t end, ContactBatch& b) const = 0;
    /// Append to b the wall contacts of particles [begin, end).
    virtual void detectWalls(const ParticleStore& p, const DetectionTables& t, std::uint32_t begin,
                             std::uint32_t end, ContactBatch& b) const = 0;

    /// The overlap of particles i and j, and of particle i with a wall (< 0: a gap), for the
    /// bed's statistics.
    virtual double pairOverlap(const ParticleStore& p, std::size_t i, std::size_t j) const
    {
        return p.radius[i] + p.radius[j] - (p.x[j] - p.x[i]).norm();
    }
    virtual double wallOverlap(const ParticleStore& p, std::size_t i, const Wall& w) const
    {
        Vec3 n;
        return p.radius[i] - w.distance(p.x[i], n);
    }

    /// A contact the detector could not evaluate is noted inside the force pass (where
    /// nothing may throw) and thrown by the engine as a BlowUpError after it.
    void throwNotedError() const
    {
        std::lock_guard<std::mutex> lock(errorMutex_);
        if (error_.empty()) return;
        std::string message;
        message.swap(error_);
        throw BlowUpError(message);
    }

protected:
    void noteError(std::string message) const
    {
        std::lock_guard<std::mutex> lock(errorMutex_);
        if (error_.empty()) error_ = std::move(message);
    }

private:
    mutable std::mutex errorMutex_;
    mutable std::string error_;
};

/// A sphere's volume, surface and moment of inertia.
inline double sphereVolume(double r) { return 4.0 / 3.0 * M_PI * r * r * r; }
inline double sphereSurface(double r) { return 4.0 * M_PI * r * r; }
inline double sphereInertia(double mass, double r) { return 0.4 * mass * r * r; }

/// Spheres: overlap = ri + rj - |xj - xi|, contact point midway in the overlap.
class SphereShape final : public ShapeModel {
public:
    std::string name() const override { return "sphere"; }
    double volume(double r) const override { return sphereVolume(r); }
    double surface(double r) const override { return sphereSurface(r); }
    double inertia(double mass, double r) const override { return sphereInertia(mass, r); }
    void detectPairs(const ParticleStore& p, NeighborList& nl, const DetectionTables& t, std::uint32_t begin,
                     std::uint32_t end, ContactBatch& b) const override;
    void detectWalls(const ParticleStore& p, const DetectionTables& t, std::uint32_t begin, std::uint32_t end,
                     ContactBatch& b) const override;
};

} // namespace sinterbed::dem
