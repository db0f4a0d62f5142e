// DemSystem's force pass: body forces, then the contacts block by block on
// the threads (the generic path: shape layer -> ContactBatch -> laws ->
// Newton's third law), then what each block gave the one above, then the
// liquid-bridge events in a fixed order.
#include "sinterbed/dem/system.hpp"
#include "vector_reuse.hpp"

#include <omp.h>

#include <algorithm>
#include <cmath>

namespace sinterbed::dem {
namespace {
constexpr std::uint32_t kChunk = 32; // particles per force-pass work item

// The body forces of particles [i0, i1) (weight and any external force), their torques
// and what they receive from the block below, cleared: the start of every force pass.
// (unaliased pointers: through the vectors each store would reload their data pointers)
void startForces(ParticleStore& p, Vec3* fBelow, Vec3* tBelow, const Vec3& g, std::size_t i0, std::size_t i1)
{
    Vec3* __restrict f = p.f.data();
    Vec3* __restrict t = p.t.data();
    Vec3* __restrict fb = fBelow;
    Vec3* __restrict tb = tBelow;
    const double* __restrict m = p.mass.data();
    for (std::size_t i = i0; i < i1; ++i) {
        f[i] = m[i] * g;
        t[i].setZero();
        fb[i].setZero();
        tb[i].setZero();
    }
    if (p.fExt.size() == p.size()) {
        const Vec3* __restrict fe = p.fExt.data();
        for (std::size_t i = i0; i < i1; ++i) f[i] += fe[i];
    }
}

// The end of the pass: what particles [i0, i1) received from the rows of the block below.
void addFromBelow(ParticleStore& p, const Vec3* fBelow, const Vec3* tBelow, std::size_t i0, std::size_t i1)
{
    Vec3* __restrict f = p.f.data();
    Vec3* __restrict t = p.t.data();
    const Vec3* __restrict fb = fBelow;
    const Vec3* __restrict tb = tBelow;
    for (std::size_t i = i0; i < i1; ++i) {
        f[i] += fb[i];
        t[i] += tb[i];
    }
}

// Kinematics at each contact point of the batch (through raw pointers and a local
// maximum: through the vectors and the batch, each store would oblige a reload of every
// address and of the maximum). Its first nPairs contacts are pairs, the rest wall contacts.
void contactKinematics(const ParticleStore& p, ContactBatch& b, std::size_t nPairs)
{
    const std::size_t nc = b.count;
    const Vec3* v = p.v.data();
    const Vec3* w = p.w.data();
    const std::uint32_t* bi = b.i.data();
    const std::int64_t* bj = b.j.data();
    const Vec3* ci = b.ci.data();
    const Vec3* cj = b.cj.data();
    const Vec3* bn = b.n.data();
    const double* ri = b.ri.data();
    const double* rj = b.rj.data();
    const double* delta = b.delta.data();
    double* __restrict vnOut = b.vn.data();
    Vec3* __restrict vtOut = b.vt.data();
    Vec3* __restrict wrOut = b.wr.data();
    double* __restrict fadhOut = b.fadh.data();
    double maxRatio = b.maxOverlapRatio;
    for (std::size_t c = 0; c < nc; ++c) {
        const std::uint32_t i = bi[c];
        Vec3 vrel = v[i] + w[i].cross(ci[c]);
        Vec3 wr = w[i];
        double rmin = ri[c];
        if (c < nPairs) {
            const std::uint32_t j = static_cast<std::uint32_t>(bj[c]);
            vrel -= v[j] + w[j].cross(cj[c]);
            wr -= w[j];
            rmin = std::min(rmin, rj[c]);
        }
        const double vn = vrel.dot(bn[c]);
        vnOut[c] = vn;
        vtOut[c] = vrel - vn * bn[c];
        wrOut[c] = wr;
        fadhOut[c] = 0.0;
        maxRatio = std::max(maxRatio, delta[c] / rmin);
    }
    b.maxOverlapRatio = maxRatio;
}

// The laws, one run of equal interaction at a time (pairs and wall contacts apart).
void applyLaws(const InteractionTable& interactions, ContactBatch& b, std::size_t nPairs, const LawContext& ctx)
{
    const std::size_t nc = b.count;
    for (std::size_t s = 0; s < nc;) {
        std::size_t e = s + 1;
        while (e < nc && b.inter[e] == b.inter[s] && (e < nPairs) == (s < nPairs)) ++e;
        interactions[b.inter[s]].apply(b, s, e, ctx);
        s = e;
    }
}

// Where a chunk's contacts go: the forces and torques of the block's particles, those
// the block above receives from it, and the contacts' active flags.
struct ContactTargets {
    Vec3 *f, *t, *fAbove, *tAbove;
    std::uint8_t *pairActive, *wallActive;
};

// Newton's third law: both partners at once (raw pointers, as in contactKinematics).
// A partner at or past blockEnd is in the block above.
void applyThirdLaw(const ContactBatch& b, std::size_t nPairs, std::uint32_t blockEnd, const ContactTargets& to)
{
    const std::size_t nc = b.count;
    Vec3* f = to.f;
    Vec3* tq = to.t;
    Vec3* fAbove = to.fAbove;
    Vec3* tAbove = to.tAbove;
    std::uint8_t* pairActive = to.pairActive;
    std::uint8_t* wActive = to.wallActive;
    const std::uint32_t* bi = b.i.data();
    const std::int64_t* bj = b.j.data();
    const std::uint64_t* slot = b.slot.data();
    const Vec3* ci = b.ci.data();
    const Vec3* cj = b.cj.data();
    const Vec3* bn = b.n.data();
    const Vec3* ft = b.ft.data();
    const Vec3* mr = b.mr.data();
    const double* fn = b.fn.data();
    const double* fadh = b.fadh.data();
    for (std::size_t c = 0; c < nc; ++c) {
        const std::uint32_t i = bi[c];
        const Vec3 F = (fadh[c] - fn[c]) * bn[c] + ft[c];
        f[i] += F;
        tq[i] += ci[c].cross(F) + mr[c];
        if (c < nPairs) {
            const std::uint32_t j = static_cast<std::uint32_t>(bj[c]);
            const bool own = j < blockEnd; // else j is in the block above
            (own ? f : fAbove)[j] -= F;
            (own ? tq : tAbove)[j] -= cj[c].cross(F) + mr[c];
            pairActive[slot[c]] = 1;
        } else {
            wActive[slot[c]] = 1;
        }
    }
}
} // namespace

void DemSystem::computeForces()
{
    prepare();
    if (needRebuild_) rebuildNeighbors();
    if (!uniformKnown_) detectUniformBed();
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
    const bool fusedFamily = fusedKernel && familyAll_;
    // Each block's force time, for the next cut between the threads' runs (one
    // thread has no cut to place, so it is not timed).
    const bool timed = team > 1;
    if (timed && blockSeconds_.size() != nBlocks) blockSeconds_.assign(nBlocks, 0.0);
    if (timed && static_cast<int>(phaseTimes.forceBusy.size()) < team) phaseTimes.forceBusy.resize(team, 0.0);
    detail::resizeReusing(belowForce_, n);
    detail::resizeReusing(belowTorque_, n);

#pragma omp parallel num_threads(team) reduction(max : maxRatio) if (par)
    {
        const int tid = omp_get_thread_num();
        // Fewer threads than asked for (OMP_DYNAMIC, a thread limit): thread 0
        // does everything, in the same order, so no block is left out.
        const bool planned = omp_get_num_threads() == team;
        const auto [i0, i1] = planned ? ownedParticles(tid, team)
                                      : std::pair<std::size_t, std::size_t>(0, tid == 0 ? n : 0);
        startForces(p, belowForce_.data(), belowTorque_.data(), g, i0, i1);
#pragma omp barrier
        ContactBatch& b = batches_[tid];
        events_[tid].clear();
        b.events = &events_[tid];
        b.liquid = p.liquid.data();
        b.maxOverlapRatio = 0.0;
        // Each thread its own contiguous run of blocks (owner-computes), in one pass: a
        // block writes only its own particles and the buffer of what the next block's
        // receive from it (belowForce_), so no two threads touch the same value.
        const std::size_t b0 = planned ? std::min(ownerBlock_[tid], nBlocks) : 0;
        const std::size_t b1 = planned ? std::min(ownerBlock_[tid + 1], nBlocks) : (tid == 0 ? nBlocks : 0);
        for (std::size_t blk = b0; blk < b1; ++blk) {
            const double tb = timed ? omp_get_wtime() : 0.0;
            const std::uint32_t r0 = nl.blockStart[blk], r1 = nl.blockStart[blk + 1];
            if (fused)
                forceChunkHertzHistory(r0, r1, b.maxOverlapRatio);
            else if (fusedFamily)
                forceChunkFamily(r0, r1, b.maxOverlapRatio);
            else
                for (std::uint32_t c0 = r0; c0 < r1; c0 += kChunk)
                    forceChunk(c0, std::min<std::uint32_t>(r1, c0 + kChunk), r1, b, ctx);
            if (timed) {
                const double sec = omp_get_wtime() - tb;
                blockSeconds_[blk] += sec;
                phaseTimes.forceBusy[tid] += sec;
            }
        }
#pragma omp barrier
        addFromBelow(p, belowForce_.data(), belowTorque_.data(), i0, i1);
        maxRatio = std::max(maxRatio, b.maxOverlapRatio);
    }
    if (timed) ++blockTimedSteps_;
    lastMaxOverlapRatio_ = maxRatio;
    shape->throwNotedError();
    processBridgeEvents();
    forcesValid_ = true;
}

double DemSystem::PhaseTimes::forceBalance() const
{
    double sum = 0.0, slowest = 0.0;
    for (double b : forceBusy) {
        sum += b;
        slowest = std::max(slowest, b);
    }
    return slowest > 0.0 ? sum / (double(forceBusy.size()) * slowest) : 1.0;
}

std::vector<double> DemSystem::blockCosts()
{
    const std::size_t nBlocks = nl.blockStart.empty() ? 0 : nl.blockStart.size() - 1;
    // Fold the force time measured since the last cut into the costs of the z
    // layers: a layer of the bed sits in the same place from one list to the next
    // while its particles' indices do not, so its cost is what carries over.
    if (blockTimedSteps_ > 0 && blockSeconds_.size() == blockLayer_.size()) {
        for (std::size_t b = 0; b < blockLayer_.size(); ++b) {
            const std::uint32_t layer = blockLayer_[b];
            if (layer >= layerCost_.size()) layerCost_.resize(layer + 1, -1.0);
            const double perStep = blockSeconds_[b] / double(blockTimedSteps_);
            layerCost_[layer] = layerCost_[layer] < 0.0 ? perStep : 0.5 * (layerCost_[layer] + perStep);
        }
    }
    // A block whose layer was never timed (the first list, a restart, a layer the
    // pour has just reached) costs its rows plus its list slots, in the measured
    // layers' seconds per row-or-slot.
    const bool layersKnown = blockLayerNew_.size() == nBlocks;
    std::vector<double> count(nBlocks), cost(nBlocks, -1.0);
    double countMeasured = 0.0, secondsMeasured = 0.0;
    for (std::size_t b = 0; b < nBlocks; ++b) {
        const std::uint32_t r0 = nl.blockStart[b], r1 = nl.blockStart[b + 1];
        const double slots = nl.offset.size() > r1 ? double(nl.offset[r1]) - double(nl.offset[r0]) : 0.0;
        count[b] = double(r1 - r0) + slots;
        const std::uint32_t layer = layersKnown ? blockLayerNew_[b] : 0;
        if (layersKnown && layer < layerCost_.size() && layerCost_[layer] >= 0.0) {
            cost[b] = layerCost_[layer];
            countMeasured += count[b];
            secondsMeasured += cost[b];
        }
    }
    const double perCount = countMeasured > 0.0 && secondsMeasured > 0.0 ? secondsMeasured / countMeasured : 1.0;
    for (std::size_t b = 0; b < nBlocks; ++b)
        if (cost[b] < 0.0) cost[b] = count[b] * perCount;
    if (layersKnown) blockLayer_ = blockLayerNew_;
    else blockLayer_.clear();
    blockSeconds_.assign(nBlocks, 0.0);
    blockTimedSteps_ = 0;
    return cost;
}

void DemSystem::assignOwners(int nt)
{
    const std::vector<double> cost = blockCosts();
    const std::size_t nBlocks = cost.size();
    ownerBlock_.assign(nt + 1, nBlocks);
    ownerBlock_[0] = 0;
    if (nt == 2) {
        // One pass takes the slower thread's run: try every cut and keep the one that
        // minimises it.
        double total = 0.0;
        for (double c : cost) total += c;
        double run0 = 0.0, best = total + 1.0;
        std::size_t cut = 0;
        for (std::size_t c = 0; c <= nBlocks; ++c) {
            const double pass = std::max(run0, total - run0);
            if (pass < best) {
                best = pass;
                cut = c;
            }
            if (c < nBlocks) run0 += cost[c];
        }
        ownerBlock_[1] = cut;
    } else {
        // Cut the run of blocks where the running cost crosses t / nt of the total.
        std::vector<double> cum(nBlocks + 1, 0.0);
        for (std::size_t b = 0; b < nBlocks; ++b) cum[b + 1] = cum[b] + cost[b];
        std::size_t b = 0;
        for (int t = 1; t < nt; ++t) {
            const double target = cum[nBlocks] * t / nt;
            while (b < nBlocks && cum[b + 1] <= target) ++b;
            ownerBlock_[t] = b;
        }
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

void DemSystem::forceChunk(std::uint32_t i0, std::uint32_t i1, std::uint32_t blockEnd, ContactBatch& b,
                           const LawContext& ctx)
{
    const std::size_t nw = walls.size();
    DetectionTables tables;
    tables.reachOfInteraction = reachOfInteraction_.data();
    tables.walls = &walls;
    tables.wallInteraction = &wallInteraction_;
    tables.wallHistory = wallHistory.data();
    tables.stride = stride_;
    tables.wallStride = wallStride_;
    tables.wallActive = wallActive.data();
    tables.wallNear = wallNear_.data();
    b.clear();
    // (a shaped granule has a wall contact per core corner)
    b.reserve(nl.offset[i1] - nl.offset[i0] + (i1 - i0) * nw * static_cast<std::size_t>(wallStride_ / stride_));
    shape->detectPairs(p, nl, tables, i0, i1, b);
    const std::size_t nPairs = b.count;
    shape->detectWalls(p, tables, i0, i1, b);
    contactKinematics(p, b, nPairs);
    applyLaws(interactions, b, nPairs, ctx);
    const ContactTargets to{p.f.data(), p.t.data(), belowForce_.data(), belowTorque_.data(), nl.active.data(),
                            wallActive.data()};
    applyThirdLaw(b, nPairs, blockEnd, to);
}

void DemSystem::processBridgeEvents()
{
    std::vector<BridgeEvent> all;
    for (auto& e : events_) all.insert(all.end(), e.begin(), e.end());
    if (all.empty()) return;
    // A pair slot and a wall slot may hold the same number: walls sort after pairs, so that
    // every event has its own place and the order does not depend on the threads' lists.
    std::sort(all.begin(), all.end(), [](const BridgeEvent& a, const BridgeEvent& b) {
        return a.wall != b.wall ? b.wall : a.slot < b.slot;
    });
    for (const BridgeEvent& e : all) {
        double& V = *e.history;
        if (e.wall) {
            if (e.rupture) {
                p.liquid[e.i] += V; // the wall keeps none
                V = 0.0;
            } else {
                const double vi = std::min(e.fraction * p.liquid[e.i], e.vmax);
                p.liquid[e.i] -= vi;
                V = vi;
            }
        } else if (e.rupture) {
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
