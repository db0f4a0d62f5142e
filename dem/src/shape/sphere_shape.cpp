#include "sinterbed/dem/shape/shape_model.hpp"

#include <algorithm>
#include <cmath>

namespace sinterbed::dem {

void SphereShape::detectPairs(const ParticleStore& p, NeighborList& nl, const DetectionTables& t,
                              std::uint32_t begin, std::uint32_t end, ContactBatch& b) const
{
    const Vec3* x = p.x.data();
    const double* r = p.radius.data();
    const double* m = p.mass.data();
    const std::uint32_t* partner = nl.partner.data();
    const std::uint16_t* inter = nl.inter.data();
    double* hist = nl.history.data();
    const std::uint32_t* offset = nl.offset.data();
    std::uint8_t* active = nl.active.data();
    const int stride = nl.stride;
    ContactBatch::Appender out(b);
    for (std::uint32_t i = begin; i < end; ++i) {
        const Vec3 xi = x[i];
        const double ri = r[i];
        for (std::uint32_t s = offset[i], e = offset[i + 1]; s < e; ++s) {
            const std::uint32_t j = partner[s];
            const Vec3 d = x[j] - xi;
            const double dist2 = d.squaredNorm();
            const double rsum = r[j] + ri;
            const double lim = rsum + t.reachOfInteraction[inter[s]];
            if (dist2 >= lim * lim) {
                // out of reach: a contact that existed has ended and forgets its history
                if (active[s]) {
                    active[s] = 0;
                    std::fill_n(hist + static_cast<std::size_t>(s) * stride, stride, 0.0);
                }
                continue;
            }
            const double dist = std::sqrt(dist2);
            const Vec3 n = d * (1.0 / dist); // one division instead of three
            const double delta = rsum - dist;
            out.push(i, j, s, inter[s], hist + static_cast<std::size_t>(s) * stride, n, (ri - 0.5 * delta) * n,
                     -(r[j] - 0.5 * delta) * n, delta, ri, r[j], m[i], m[j]);
        }
    }
    out.done();
}

void SphereShape::detectWalls(const ParticleStore& p, const DetectionTables& t, std::uint32_t begin,
                              std::uint32_t end, ContactBatch& b) const
{
    const auto& walls = *t.walls;
    const std::size_t nw = walls.size();
    ContactBatch::Appender out(b);
    for (std::uint32_t i = begin; i < end; ++i) {
        const double ri = p.radius[i];
        for (std::size_t w = 0; w < nw; ++w) {
            const std::size_t ws = static_cast<std::size_t>(i) * nw + w;
            if (!t.wallNear[ws]) continue; // beyond reach + skin at the last list build
            const std::uint16_t it = (*t.wallInteraction)[w][p.material[i]];
            Vec3 n;
            const double dist = walls[w]->distance(p.x[i], n);
            const double delta = ri - dist;
            if (delta <= -t.reachOfInteraction[it]) {
                if (t.wallActive[ws]) {
                    t.wallActive[ws] = 0;
                    std::fill_n(t.wallHistory + ws * t.wallStride, t.stride, 0.0);
                }
                continue;
            }
            out.push(i, -1 - static_cast<std::int64_t>(w), ws, it, t.wallHistory + ws * t.wallStride, n,
                     (ri - 0.5 * delta) * n, Vec3::Zero(), delta, ri, 0.0, p.mass[i], 0.0);
        }
    }
    out.done();
}

} // namespace sinterbed::dem
