// Granules of rounded convex shapes, one shape per material (a sphere is the
// point core swept by its radius). A pair touches where its rounded bodies do
// (GJK between the placed cores); the contact is handed to the laws with the
// rounding radii as the curvature radii, the branch vectors to the contact
// point and the normal between the cores' closest points, so every law works
// unchanged. Each pair slot keeps the pair's last normal: most pairs whose bounding
// balls meet are apart, and the axis that parted them one step before still parts
// them, at the cost of two support points instead of a GJK search; and the vertices of
// the last search's simplex, from which the next search starts. A wall (a plane or the pot's cylinder, whose particle sides are
// convex) is nearest a body at one of its core's corners; the contact point is
// the corners' mean weighted by their overlaps, so a face lying flat pushes at
// its middle and the point moves smoothly as the body tilts.
#pragma once
#include "sinterbed/dem/shape/rounded_solid.hpp"
#include "sinterbed/dem/shape/shape_model.hpp"

#include <vector>

namespace sinterbed::dem {

class RoundedShapes final : public ShapeModel {
public:
    /// One solid per material, in the materials' order.
    explicit RoundedShapes(std::vector<RoundedSolid> perMaterial);
    std::string name() const override { return "rounded"; }
    bool oriented() const override { return true; }
    /// The pair's last normal (3 doubles): an axis that likely still separates a pair that was
    /// apart; then the vertices of its last GJK simplex (4 doubles), the next search's start.
    int pairHistorySize() const override { return kAxisDoubles + kSimplexDoubles; }
    static constexpr int kAxisDoubles = 3;
    static constexpr int kSimplexDoubles = 4;
    const RoundedSolid* solid(std::uint16_t material) const override;
    // a sphere's, for the scalar callers (addParticle takes the solid's own)
    double volume(double r) const override { return sphereVolume(r); }
    double surface(double r) const override { return sphereSurface(r); }
    double inertia(double mass, double r) const override { return sphereInertia(mass, r); }
    double pairOverlap(const ParticleStore& p, std::size_t i, std::size_t j) const override;
    double wallOverlap(const ParticleStore& p, std::size_t i, const Wall& w) const override;
    void detectPairs(const ParticleStore& p, NeighborList& nl, const DetectionTables& t, std::uint32_t begin,
                     std::uint32_t end, ContactBatch& b) const override;
    void detectWalls(const ParticleStore& p, const DetectionTables& t, std::uint32_t begin, std::uint32_t end,
                     ContactBatch& b) const override;

private:
    std::vector<RoundedSolid> solids_;
};

} // namespace sinterbed::dem
