#include "sinterbed/dem/wall/wall.hpp"

#include <fmt/format.h>

#include <cmath>

namespace sinterbed::dem {

PlaneWall::PlaneWall(std::uint16_t material, const Vec3& point, const Vec3& inward)
    : Wall(material), point_(point), inward_(inward.normalized())
{
}

double PlaneWall::distance(const Vec3& p, Vec3& towardsWall) const
{
    towardsWall = -inward_;
    return (p - point_).dot(inward_);
}

std::string PlaneWall::signature() const
{
    return fmt::format("plane material {} point {:.17g} {:.17g} {:.17g} inward {:.17g} {:.17g} {:.17g}", material(),
                       point_.x(), point_.y(), point_.z(), inward_.x(), inward_.y(), inward_.z());
}

void PlaneWall::bound(Vec3& lo, Vec3& hi) const
{
    // Only axis-aligned planes bound the domain.
    for (int k = 0; k < 3; ++k) {
        if (std::abs(inward_[k]) > 1.0 - 1e-12) {
            if (inward_[k] > 0) lo[k] = std::max(lo[k], point_[k]);
            else hi[k] = std::min(hi[k], point_[k]);
        }
    }
}

CylinderWall::CylinderWall(std::uint16_t material, double cx, double cy, double radius)
    : Wall(material), cx_(cx), cy_(cy), radius_(radius)
{
}

double CylinderWall::distance(const Vec3& p, Vec3& towardsWall) const
{
    const double dx = p.x() - cx_, dy = p.y() - cy_;
    const double rho = std::sqrt(dx * dx + dy * dy);
    const double inv = 1.0 / rho;
    if (rho > 0.0) towardsWall = Vec3(dx * inv, dy * inv, 0.0);
    else towardsWall = Vec3(1.0, 0.0, 0.0);
    return radius_ - rho;
}

std::string CylinderWall::signature() const
{
    return fmt::format("cylinder material {} axis {:.17g} {:.17g} radius {:.17g}", material(), cx_, cy_, radius_);
}

void CylinderWall::bound(Vec3& lo, Vec3& hi) const
{
    lo.x() = std::max(lo.x(), cx_ - radius_);
    lo.y() = std::max(lo.y(), cy_ - radius_);
    hi.x() = std::min(hi.x(), cx_ + radius_);
    hi.y() = std::min(hi.y(), cy_ + radius_);
}

} // namespace sinterbed::dem
