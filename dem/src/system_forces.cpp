// DemSystem's force pass: body forces, then the contacts block by block on
// the threads (the generic path: shape layer -> ContactBatch -> laws ->
// Newton's third law), then the liquid-bridge events in a fixed order.
#include "sinterbed/dem/system.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace sinterbed::dem {
namespace {
constexpr std::uint32_t kChunk = 32; // particles per force-pass work item
} // namespace

void DemSystem::computeForces()
{
    prepare();
    if (needRebuild_) rebuildNeighbors();
    const std::size_t n = p.size();
    const int nt = omp_get_max_threads();
    if (static_cast<int>(batches_.size()) < nt) batches_.resize(nt);
    if (static_cast<int>(events_.size()) < nt) events_.resize(nt);
    const LawContext ctx{dt};
    double maxRatio = 0.0;
    const Vec3 g = gravity;
    const bool par = n >= parallelMin;
    const int team = par ? nt : 1;
    if (ownerAtRebuild_ != rebuilds || static_cast<int>(ownerBlock_.size()) != team + 1) assignOwners(team);
    const std::size_t nBlocks = nl.blockStart.empty() ? 0 : nl.blockStart.size() - 1;
    const bool fused = fusedKernel && hertzHistoryAll_;

#pragma omp parallel num_threads(team) reduction(max : maxRatio) if (par)
    {
        const int tid = omp_get_thread_num();
        // Fewer threads than asked for (OMP_DYNAMIC, a thread limit): thread 0
        // does everything, in the same order, so no block is left out.
        const bool planned = omp_get_num_threads() == team;
        const auto [i0, i1] = planned ? ownedParticles(tid, team)
                                      : std::pair<std::size_t, std::size_t>(0, tid == 0 ? n : 0);
        for (std::size_t i = i0; i < i1; ++i) {
            p.f[i] = p.mass[i] * g;
            p.t[i].setZero();
        }
        if (p.fExt.size() == n)
            for (std::size_t i = i0; i < i1; ++i) p.f[i] += p.fExt[i];
#pragma omp barrier
        ContactBatch& b = batches_[tid];
        events_[tid].clear();
        b.events = &events_[tid];
        b.liquid = p.liquid.data();
        b.maxOverlapRatio = 0.0;
        // Even blocks, then odd blocks: a block writes only to itself and the
        // next one, so blocks of one parity never touch the same particle.
        // Each thread its own contiguous run of blocks (owner-computes).
        const std::size_t b0 = planned ? std::min(ownerBlock_[tid], nBlocks) : 0;
        const std::size_t b1 = planned ? std::min(ownerBlock_[tid + 1], nBlocks) : (tid == 0 ? nBlocks : 0);
        for (std::size_t parity = 0; parity < 2; ++parity) {
            for (std::size_t blk = b0 + ((b0 & 1) != parity); blk < b1; blk += 2) {
                if (fused)
                    forceChunkHertzHistory(nl.blockStart[blk], nl.blockStart[blk + 1], b.maxOverlapRatio);
                else
                    for (std::uint32_t c0 = nl.blockStart[blk]; c0 < nl.blockStart[blk + 1]; c0 += kChunk)
                        forceChunk(c0, std::min<std::uint32_t>(nl.blockStart[blk + 1], c0 + kChunk), b, ctx);
            }
#pragma omp barrier
        }
        maxRatio = std::max(maxRatio, b.maxOverlapRatio);
    }
    lastMaxOverlapRatio_ = maxRatio;
    processBridgeEvents();
    forcesValid_ = true;
}

void DemSystem::assignOwners(int nt)
{
    // Cost of a block ~ its rows plus its list slots; cut the run of blocks where
    // the running cost crosses t / nt of the total.
    const std::size_t nBlocks = nl.blockStart.empty() ? 0 : nl.blockStart.size() - 1;
    std::vector<double> cum(nBlocks + 1, 0.0);
    for (std::size_t b = 0; b < nBlocks; ++b) {
        const std::uint32_t r0 = nl.blockStart[b], r1 = nl.blockStart[b + 1];
        const double slots = nl.offset.size() > r1 ? double(nl.offset[r1]) - double(nl.offset[r0]) : 0.0;
        cum[b + 1] = cum[b] + double(r1 - r0) + slots;
    }
    ownerBlock_.assign(nt + 1, nBlocks);
    ownerBlock_[0] = 0;
    std::size_t b = 0;
    for (int t = 1; t < nt; ++t) {
        const double target = cum[nBlocks] * t / nt;
        while (b < nBlocks && cum[b + 1] <= target) ++b;
        ownerBlock_[t] = b;
    }
    ownerAtRebuild_ = rebuilds;
}

std::pair<std::size_t, std::size_t> DemSystem::ownedParticles(int t, int nt) const
{
    const std::size_t n = p.size();
    auto start = [&](int k) -> std::size_t {
        if (k <= 0) return 0;
        if (k >= nt || ownerBlock_.size() != static_cast<std::size_t>(nt) + 1) return k >= nt ? n : n * k / nt;
        const std::size_t blk = ownerBlock_[k];
        return blk < nl.blockStart.size() ? std::min<std::size_t>(n, nl.blockStart[blk]) : n;
    };
    return {start(t), std::max(start(t), start(t + 1))};
}

void DemSystem::forceChunk(std::uint32_t i0, std::uint32_t i1, ContactBatch& b, const LawContext& ctx)
{
    const std::size_t nw = walls.size();
    DetectionTables tables;
    tables.reachOfInteraction = reachOfInteraction_.data();
    tables.walls = &walls;
    tables.wallInteraction = &wallInteraction_;
    tables.wallHistory = wallHistory.data();
    tables.stride = stride_;
    tables.wallActive = wallActive.data();
    tables.wallNear = wallNear_.data();
    b.clear();
    b.reserve(nl.offset[i1] - nl.offset[i0] + (i1 - i0) * nw);
    shape->detectPairs(p, nl, tables, i0, i1, b);
    const std::size_t nPairs = b.count;
    shape->detectWalls(p, tables, i0, i1, b);
    const std::size_t nc = b.count;
    // Kinematics at the contact point.
    for (std::size_t c = 0; c < nc; ++c) {
        const std::uint32_t i = b.i[c];
        Vec3 vrel = p.v[i] + p.w[i].cross(b.ci[c]);
        Vec3 wr = p.w[i];
        double rmin = b.ri[c];
        if (c < nPairs) {
            const std::uint32_t j = static_cast<std::uint32_t>(b.j[c]);
            vrel -= p.v[j] + p.w[j].cross(b.cj[c]);
            wr -= p.w[j];
            rmin = std::min(rmin, b.rj[c]);
        }
        const double vn = vrel.dot(b.n[c]);
        b.vn[c] = vn;
        b.vt[c] = vrel - vn * b.n[c];
        b.wr[c] = wr;
        b.fadh[c] = 0.0;
        b.maxOverlapRatio = std::max(b.maxOverlapRatio, b.delta[c] / rmin);
    }
    // Laws, one run of equal interaction at a time.
    for (std::size_t s = 0; s < nc;) {
        std::size_t e = s + 1;
        while (e < nc && b.inter[e] == b.inter[s] && (e < nPairs) == (s < nPairs)) ++e;
        interactions[b.inter[s]].apply(b, s, e, ctx);
        s = e;
    }
    // Newton's third law: both partners at once.
    for (std::size_t c = 0; c < nc; ++c) {
        const std::uint32_t i = b.i[c];
        const Vec3 F = (b.fadh[c] - b.fn[c]) * b.n[c] + b.ft[c];
        p.f[i] += F;
        p.t[i] += b.ci[c].cross(F) + b.mr[c];
        if (c < nPairs) {
            const std::uint32_t j = static_cast<std::uint32_t>(b.j[c]);
            p.f[j] -= F;
            p.t[j] -= b.cj[c].cross(F) + b.mr[c];
            nl.active[b.slot[c]] = 1;
        } else {
            wallActive[b.slot[c]] = 1;
        }
    }
}

void DemSystem::processBridgeEvents()
{
    std::vector<BridgeEvent> all;
    for (auto& e : events_) all.insert(all.end(), e.begin(), e.end());
    if (all.empty()) return;
    std::sort(all.begin(), all.end(), [](const BridgeEvent& a, const BridgeEvent& b) { return a.slot < b.slot; });
    for (const BridgeEvent& e : all) {
        double& V = *e.history;
        if (e.rupture) {
            p.liquid[e.i] += 0.5 * V;
            p.liquid[e.j] += 0.5 * V;
            V = 0.0;
        } else {
            double vi = e.fraction * p.liquid[e.i], vj = e.fraction * p.liquid[e.j];
            const double tot = vi + vj;
            if (tot > e.vmax) {
                vi *= e.vmax / tot;
                vj *= e.vmax / tot;
            }
            p.liquid[e.i] -= vi;
            p.liquid[e.j] -= vj;
            V = vi + vj;
        }
    }
}

} // namespace sinterbed::dem
