#include "sinterbed/dem/neighbor/hierarchical_grid.hpp"
#include "../vector_reuse.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <stdexcept>

namespace sinterbed::dem {

void HierarchicalGrid::Level::coords(const Vec3& x, long& ix, long& iy, long& iz) const
{
    // Clamping keeps a stray particle in the outer cells; it is still found
    // by neighbours there, and the blow-up check reports it anyway.
    ix = std::clamp(static_cast<long>(std::floor((x.x() - origin.x()) / h)), 0L, nx - 1);
    iy = std::clamp(static_cast<long>(std::floor((x.y() - origin.y()) / h)), 0L, ny - 1);
    iz = std::clamp(static_cast<long>(std::floor((x.z() - origin.z()) / h)), 0L, nz - 1);
}

void HierarchicalGrid::build(const ParticleStore& p, const Vec3& lo, const Vec3& hi, double extra, int threads)
{
    const std::size_t n = p.size();
    detail::assignReusing(levelOf_, n, std::uint8_t{0});
    coarseSorted_ = false;
    if (n == 0) {
        levels_.clear();
        return;
    }
    std::vector<std::size_t> count;
    sizeLevels(p, lo, hi, extra, count);
    const int nl = static_cast<int>(levels_.size());
    // Bin: counting sort by cell for dense levels, sort by key for hashed ones.
    std::vector<std::uint64_t>& key = key_;
    detail::resizeReusing(key, n);
    detail::resizeReusing(coarseKey_, n);
    const Level& C = levels_.back();
#pragma omp parallel for schedule(static) num_threads(threads) if (threads > 1)
    for (std::size_t i = 0; i < n; ++i) {
        const Level& L = levels_[levelOf_[i]];
        long ix, iy, iz;
        L.coords(p.x[i], ix, iy, iz);
        key[i] = L.key(ix, iy, iz);
        if (&L != &C) C.coords(p.x[i], ix, iy, iz);
        coarseKey_[i] = C.key(ix, iy, iz);
    }
    coarseSorted_ = std::is_sorted(coarseKey_.begin(), coarseKey_.end());
    for (int l = 0; l < nl; ++l) binLevel(l, count[l]);
}

void HierarchicalGrid::sizeLevels(const ParticleStore& p, const Vec3& lo, const Vec3& hi, double extra,
                                  std::vector<std::size_t>& count)
{
    const std::size_t n = p.size();
    double smin = 1e300, smax = 0;
    for (double r : p.radius) {
        smin = std::min(smin, 2 * r + extra);
        smax = std::max(smax, 2 * r + extra);
    }
    const int nl = 1 + std::max(0, static_cast<int>(std::ceil(std::log2(smax / smin) - 1e-9)));
    levels_.resize(nl); // a kept level's arrays are reset by binLevel, their memory reused
    count.assign(nl, 0);
    std::vector<double> rmax(nl, 0.0);
    for (std::size_t i = 0; i < n; ++i) {
        const double s = 2 * p.radius[i] + extra;
        int l = std::max(0, static_cast<int>(std::ceil(std::log2(s / smin) - 1e-9)));
        l = std::min(l, nl - 1);
        levelOf_[i] = static_cast<std::uint8_t>(l);
        ++count[l];
        rmax[l] = std::max(rmax[l], p.radius[i]);
    }
    const Vec3 span = hi - lo;
    for (int l = 0; l < nl; ++l) {
        Level& L = levels_[l];
        // The coarsest level's cells hold its largest search size and no more: the
        // doubling would make them up to twice that, and each z layer of them is a
        // block of the threads' force pass, so thicker layers mean fewer blocks to
        // share between the threads (and more candidates per coarse particle).
        L.h = l == nl - 1 ? smax : smin * std::ldexp(1.0, l);
        L.rmax = rmax[l];
        L.origin = lo - Vec3::Constant(L.h);
        L.nx = std::max(1L, static_cast<long>(std::ceil(span.x() / L.h)) + 2);
        L.ny = std::max(1L, static_cast<long>(std::ceil(span.y() / L.h)) + 2);
        L.nz = std::max(1L, static_cast<long>(std::ceil(span.z() / L.h)) + 2);
        const double ncell = static_cast<double>(L.nx) * L.ny * L.nz;
        L.dense = ncell <= 8.0 * count[l] + 65536.0;
    }
}

void HierarchicalGrid::binLevel(int l, std::size_t count)
{
    const std::size_t n = levelOf_.size();
    const std::vector<std::uint64_t>& key = key_;
    Level& L = levels_[l];
    L.members.clear();
    L.cells.clear();
    detail::reserveReusing(L.members, count);
    if (count == 0) return;
    if (L.dense) {
        const std::size_t nc = static_cast<std::size_t>(L.nx) * L.ny * L.nz;
        detail::assignReusing(L.cellStart, nc + 1, 0u);
        for (std::size_t i = 0; i < n; ++i)
            if (levelOf_[i] == l) ++L.cellStart[key[i] + 1];
        for (std::size_t c = 0; c < nc; ++c) L.cellStart[c + 1] += L.cellStart[c];
        L.members.resize(count);
        std::vector<std::uint32_t>& fill = count_;
        detail::resizeReusing(fill, nc);
        std::copy_n(L.cellStart.begin(), nc, fill.begin());
        for (std::size_t i = 0; i < n; ++i)
            if (levelOf_[i] == l) L.members[fill[key[i]]++] = static_cast<std::uint32_t>(i);
    } else {
        for (std::size_t i = 0; i < n; ++i)
            if (levelOf_[i] == l) L.members.push_back(static_cast<std::uint32_t>(i));
        std::stable_sort(L.members.begin(), L.members.end(),
                         [&](std::uint32_t a, std::uint32_t b) { return key[a] < key[b]; });
        for (std::uint32_t k = 0; k < L.members.size();) {
            std::uint32_t e = k;
            while (e < L.members.size() && key[L.members[e]] == key[L.members[k]]) ++e;
            L.cells[key[L.members[k]]] = {k, e};
            k = e;
        }
    }
}

void HierarchicalGrid::spatialOrder(std::vector<std::uint32_t>& order)
{
    const std::size_t n = coarseKey_.size();
    detail::resizeReusing(order, n);
    if (n == 0) return;
    const Level& C = levels_.back();
    const std::size_t nc = static_cast<std::size_t>(C.nx) * C.ny * C.nz;
    if (nc <= 4 * n + 65536) {
        // counting sort: O(n + cells), stable
        std::vector<std::uint32_t>& start = count_;
        detail::assignReusing(start, nc + 1, 0u);
        for (std::uint64_t k : coarseKey_) ++start[k + 1];
        for (std::size_t c = 0; c < nc; ++c) start[c + 1] += start[c];
        for (std::size_t i = 0; i < n; ++i) order[start[coarseKey_[i]]++] = static_cast<std::uint32_t>(i);
    } else {
        std::iota(order.begin(), order.end(), 0u);
        std::stable_sort(order.begin(), order.end(),
                         [&](std::uint32_t a, std::uint32_t b) { return coarseKey_[a] < coarseKey_[b]; });
    }
}

std::vector<std::uint32_t> HierarchicalGrid::layerStarts(std::vector<std::uint32_t>* layerIds) const
{
    std::vector<std::uint32_t> starts;
    if (layerIds) layerIds->clear();
    const std::size_t n = coarseKey_.size();
    if (levels_.empty()) return {0};
    const Level& C = levels_.back();
    const std::uint64_t perLayer = static_cast<std::uint64_t>(C.nx) * C.ny;
    std::uint64_t last = ~0ull;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint64_t layer = coarseKey_[i] / perLayer;
        if (layer != last) {
            if (last != ~0ull && layer < last) throw std::logic_error("layerStarts: particles not sorted");
            starts.push_back(static_cast<std::uint32_t>(i));
            if (layerIds) layerIds->push_back(static_cast<std::uint32_t>(layer));
            last = layer;
        }
    }
    starts.push_back(static_cast<std::uint32_t>(n));
    return starts;
}

std::size_t HierarchicalGrid::memoryBytes() const
{
    std::size_t b = levelOf_.capacity() + (coarseKey_.capacity() + key_.capacity()) * 8 + count_.capacity() * 4;
    for (const Level& L : levels_)
        b += (L.members.capacity() + L.cellStart.capacity()) * 4 +
             L.cells.size() * (sizeof(std::uint64_t) + 2 * sizeof(std::uint32_t) + 2 * sizeof(void*)) +
             L.cells.bucket_count() * sizeof(void*);
    return b;
}

} // namespace sinterbed::dem
