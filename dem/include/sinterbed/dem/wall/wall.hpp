// Wall geometry: each wall answers "how far is this point from my surface and
// in which direction". The shape layer turns that into a contact; the laws
// never see the wall's geometry.
#pragma once
#include "sinterbed/dem/types.hpp"

#include <memory>
#include <string>
#include <vector>

namespace sinterbed::dem {

class Wall {
public:
    explicit Wall(std::uint16_t material) : material_(material) {}
    virtual ~Wall() = default;
    virtual std::string kind() const = 0;
    /// Distance from p to the surface on the particle side (negative once p
    /// is past it) and the unit normal from p towards the wall.
    virtual double distance(const Vec3& p, Vec3& towardsWall) const = 0;
    /// Axis-aligned box that holds the particle side of this wall, where it is
    /// bounded; used to size the domain. Unbounded directions stay infinite.
    virtual void bound(Vec3& lo, Vec3& hi) const = 0;
    /// Kind, material and geometry as text, stored in checkpoints so that a run is
    /// not continued against other walls (an STL file edited between two runs).
    virtual std::string signature() const = 0;
    std::uint16_t material() const { return material_; }

private:
    std::uint16_t material_;
};

/// Infinite plane through `point`; particles live on the side `inward` points to.
class PlaneWall final : public Wall {
public:
    PlaneWall(std::uint16_t material, const Vec3& point, const Vec3& inward);
    std::string kind() const override { return "plane"; }
    double distance(const Vec3& p, Vec3& towardsWall) const override;
    void bound(Vec3& lo, Vec3& hi) const override;
    std::string signature() const override;
    const Vec3& point() const { return point_; }
    const Vec3& inward() const { return inward_; }

private:
    Vec3 point_, inward_;
};

/// Inner surface of a vertical cylinder (axis parallel to z through (cx, cy)):
/// particles live inside.
class CylinderWall final : public Wall {
public:
    CylinderWall(std::uint16_t material, double cx, double cy, double radius);
    std::string kind() const override { return "cylinder"; }
    double distance(const Vec3& p, Vec3& towardsWall) const override;
    void bound(Vec3& lo, Vec3& hi) const override;
    std::string signature() const override;
    double radius() const { return radius_; }
    double cx() const { return cx_; }
    double cy() const { return cy_; }

private:
    double cx_, cy_, radius_;
};

} // namespace sinterbed::dem
