// Random placement of a pour's particles in its zone, clear of the particles already in or
// near it: the engine's pour and the LAMMPS deck's batches place them the same way.
#pragma once
#include "sinterbed/dem/pour/pour_settle.hpp"
#include "sinterbed/dem/size_sampler.hpp"

#include <cmath>
#include <cstdint>
#include <random>
#include <unordered_map>
#include <vector>

namespace sinterbed::dem {

class ZonePlacer {
public:
    /// The zone of `pour` between zoneBottom and zoneTop (the pour's own, or moved after the
    /// bed); cell: the overlap grid's cell, at least the largest diameter.
    ZonePlacer(const PourSpec& pour, double cell, double zoneBottom, double zoneTop)
        : pour_(pour), cell_(cell), bottom_(zoneBottom), top_(zoneTop)
    {
    }
    /// A particle already there, which new ones must not overlap.
    void occupy(const Vec3& x, double r)
    {
        auto& c = cells_[key(x)];
        c.centres.push_back(x);
        c.radii.push_back(r);
    }
    /// Up to pour.maxAttempts random tries (radius, angle, height drawn from rng in that order)
    /// for a particle of radius r wholly inside the zone and clear of the others; on success it
    /// is occupied and x holds its centre.
    bool place(double r, Rng& rng, Vec3& x)
    {
        std::uniform_real_distribution<double> u(0.0, 1.0);
        const double rr = pour_.zoneRadius - r, zlo = bottom_ + r, zhi = top_ - r;
        for (int a = 0; a < pour_.maxAttempts && rr > 0 && zhi > zlo; ++a) {
            const double rho = rr * std::sqrt(u(rng)), th = 2 * M_PI * u(rng);
            x = Vec3(pour_.zoneCentreX + rho * std::cos(th), pour_.zoneCentreY + rho * std::sin(th),
                     zlo + (zhi - zlo) * u(rng));
            if (fits(x, r)) {
                occupy(x, r);
                return true;
            }
        }
        return false;
    }

private:
    struct Cell {
        std::vector<Vec3> centres;
        std::vector<double> radii;
    };
    std::uint64_t key(const Vec3& x) const
    {
        const long ix = static_cast<long>(std::floor(x.x() / cell_)) & 0x1FFFFF;
        const long iy = static_cast<long>(std::floor(x.y() / cell_)) & 0x1FFFFF;
        const long iz = static_cast<long>(std::floor(x.z() / cell_)) & 0x1FFFFF;
        return (static_cast<std::uint64_t>(iz) << 42) | (static_cast<std::uint64_t>(iy) << 21) |
               static_cast<std::uint64_t>(ix);
    }
    bool fits(const Vec3& x, double r) const
    {
        for (int dz = -1; dz <= 1; ++dz)
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    auto it = cells_.find(key(x + Vec3(dx, dy, dz) * cell_));
                    if (it == cells_.end()) continue;
                    const Cell& c = it->second;
                    for (std::size_t k = 0; k < c.centres.size(); ++k)
                        if ((c.centres[k] - x).squaredNorm() < (r + c.radii[k]) * (r + c.radii[k])) return false;
                }
        return true;
    }
    const PourSpec& pour_;
    double cell_, bottom_, top_;
    std::unordered_map<std::uint64_t, Cell> cells_;
};

} // namespace sinterbed::dem
