// DemSystem's neighbour-list rebuild: the hierarchical grid, the spatial
// sort of the particles (and of their contact histories), the Verlet rows
// and the particle-wall proximity flags.
#include "sinterbed/dem/system.hpp"
#include "system_constants.hpp"
#include "system_wall_distance.hpp"
#include "vector_reuse.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <algorithm>
#include <cmath>
#include <numeric>

namespace sinterbed::dem {
namespace {
constexpr std::size_t kSearchChunk = 512; ///< rows per unit of the candidate search's schedule
}
using detail::assignReusing;
using detail::kNoInteraction;
using detail::resizeReusing;

void DemSystem::permuteWallContacts(const std::vector<std::uint32_t>& order)
{
    // Few particles touch a wall, and only their entries hold anything (a contact that
    // ends is zeroed): those are lifted out, the arrays cleared and resized to the new
    // particle count, and the entries set back at their particles' new places. No second
    // array of the full size (with five walls it would be 120 B per particle).
    const std::size_t nw = walls.size(), st = static_cast<std::size_t>(wallStride_);
    if (nw == 0) return;
    const std::size_t n = order.size();
    std::vector<std::size_t>& to = wallMovedTo_;
    std::vector<double>& hist = wallMovedHistory_;
    std::vector<std::uint8_t>& act = wallMovedActive_;
    to.clear();
    hist.clear();
    act.clear();
    for (std::size_t k = 0; k < n; ++k)
        for (std::size_t w = 0; w < nw; ++w) {
            const std::size_t from = static_cast<std::size_t>(order[k]) * nw + w;
            const double* h = &wallHistory[from * st];
            if (!wallActive[from] && std::all_of(h, h + st, [](double x) { return x == 0.0; })) continue;
            to.push_back(k * nw + w);
            hist.insert(hist.end(), h, h + st);
            act.push_back(wallActive[from]);
        }
    wallHistory.assign(n * nw * st, 0.0); // in the memory the arrays have
    wallActive.assign(n * nw, 0);
    for (std::size_t m = 0; m < to.size(); ++m) {
        std::copy_n(&hist[m * st], st, &wallHistory[to[m] * st]);
        wallActive[to[m]] = act[m];
    }
}

void DemSystem::releaseRebuildWorkspace()
{
    spareList_ = NeighborList{};
    found_ = {};
    permuteScratch_ = ParticleStore::PermuteScratch{};
    wallMovedTo_ = {};
    wallMovedHistory_ = {};
    wallMovedActive_ = {};
}

// A bed of one radius, mass and material (checked exactly: the fused loop then takes
// R*, m* and the coefficients as constants, which must equal every pair's). Known
// again after a restart before the first force pass, so that a resumed run takes the
// same loop as the uninterrupted one (the two round differently).
void DemSystem::detectUniformBed()
{
    const std::size_t n = p.size();
    uniform_ = n > 0;
    for (std::size_t i = 1; i < n && uniform_; ++i)
        uniform_ = p.radius[i] == p.radius[0] && p.mass[i] == p.mass[0] && p.material[i] == p.material[0];
    if (uniform_) {
        uniformRadius_ = p.radius[0];
        uniformMass_ = p.mass[0];
        uniformInteraction_ = ppInteraction_[p.material[0] * materials.size() + p.material[0]];
        uniform_ = uniformInteraction_ != kNoInteraction;
    }
    uniformKnown_ = true;
}

void DemSystem::rebuildNeighbors()
{
    prepare();
    const std::size_t n = p.size();
    const std::size_t nw = walls.size();
    checkNewWallInteractions();
    wallHistory.resize(n * nw * wallStride_, 0.0);
    wallActive.resize(n * nw, 0);
    sortSpatially(n >= parallelMin ? omp_get_max_threads() : 1);
    detectUniformBed();
    NeighborList old = std::move(nl);
    const std::size_t oldRows = listRows_;
    nl = std::move(spareList_); // every array is refilled below, into the memory it has
    nl.stride = stride_;
    nl.blockStart = grid_.layerStarts(&blockLayerNew_);
    searchCandidatePairs();
    fillListRows();
    carryPairHistory(old, oldRows);
    flagNearWalls();
    spareList_ = std::move(old);
    if (stepCount - lastRebuildStep_ >= kKeepWorkspaceSteps) releaseRebuildWorkspace();
    lastRebuildStep_ = stepCount;
    listRows_ = n;
    needRebuild_ = false;
    maxDisp2_ = 0;
    dispSpread2_ = 0;
    ++rebuilds;
}

void DemSystem::checkNewWallInteractions() const
{
    // Every particle material present must have its interactions defined (the particles
    // of the last list were checked when it was built).
    const std::size_t n = p.size();
    const std::size_t nw = walls.size();
    for (std::size_t i = listRows_; i < n; ++i)
        for (std::size_t w = 0; w < nw; ++w)
            if (wallInteraction_[w][p.material[i]] == kNoInteraction)
                throw DemError(fmt::format("no particle-wall interaction between material \"{}\" and wall {} "
                                           "(material \"{}\")",
                                           materials[p.material[i]].name, w, materials[walls[w]->material()].name));
}

void DemSystem::sortSpatially(int team)
{
    // The grid's bins, and order_ (new k <- old order_[k]) with the particles and their
    // wall contacts in it: nearby particles get nearby indices.
    const std::size_t n = p.size();
    grid_.build(p, domainLo, domainHi, extra_, team);
    std::vector<std::uint32_t>& order = order_;
    if (grid_.coarseSorted()) { // no particle changed coarse cell: already sorted and binned
        resizeReusing(order, n);
        std::iota(order.begin(), order.end(), 0u);
    } else {
        grid_.spatialOrder(order);
        p.permute(order, permuteScratch_, team);
        permuteWallContacts(order);
        grid_.build(p, domainLo, domainHi, extra_, team); // bins in the new order
    }
}

void DemSystem::searchCandidatePairs()
{
    // Candidate search in chunks of rows, handed out to the threads as they
    // come free (the dense bed's rows cost more than those of the particles
    // still falling); each pair is stored in the row of its lower index. Rows
    // are filled in chunk order, i.e. in the order the pairs were generated (by
    // generating particle), which does not depend on the thread count.
    const std::size_t n = p.size();
    const std::size_t nChunks = (n + kSearchChunk - 1) / kSearchChunk;
    std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>>& found = found_;
    found.resize(nChunks);
    const double extra = extra_;
#pragma omp parallel for schedule(dynamic, 1) if (n >= parallelMin)
    for (std::size_t c = 0; c < nChunks; ++c) {
        // The pairs go into a vector whose header lives on this thread's stack: the
        // chunks' entries of `found` share cache lines, and each push writes its end.
        std::vector<std::pair<std::uint32_t, std::uint32_t>> out;
        out.swap(found[c]);
        const std::size_t e = std::min(n, (c + 1) * kSearchChunk);
        // (raw pointers: through the vectors each push would reload their data pointers)
        const Vec3* x = p.x.data();
        const double* rad = p.radius.data();
        // Every candidate is written and the count advances only if it is within reach:
        // about one in five is, at random, so a branch on it would mispredict often.
        // The size grows (rarely) before a write could pass the end; it starts at the
        // capacity the last list's pairs left.
        std::size_t m = 0;
        out.resize(std::max<std::size_t>(64, out.capacity()));
        for (std::size_t i = c * kSearchChunk; i < e; ++i) {
            const Vec3 xi = x[i];
            const double ri = rad[i] + extra;
            const std::uint32_t ii = static_cast<std::uint32_t>(i);
            grid_.forEachCandidate(ii, xi, ri, [&](std::uint32_t j) {
                if (m == out.size()) out.resize(2 * m);
                const double cut = ri + rad[j];
                out[m] = {std::min(ii, j), std::max(ii, j)};
                m += (x[j] - xi).squaredNorm() < cut * cut;
            });
        }
        out.resize(m);
        found[c].swap(out);
    }
}

void DemSystem::fillListRows()
{
    // The rows of the new list from the candidate pairs (in the order they were found),
    // with their slots' interactions, history and flags still to be set.
    const std::size_t n = p.size();
    const auto& found = found_;
    assignReusing(nl.offset, n + 1, 0u);
    std::size_t ns = 0;
    for (const auto& f : found) {
        ns += f.size();
        for (const auto& pr : f) ++nl.offset[pr.first + 1];
    }
    if (ns > 0xFFFFFFF0ull) throw DemError("neighbour list exceeds 2^32 slots");
    for (std::size_t i = 0; i < n; ++i) nl.offset[i + 1] += nl.offset[i];
    resizeReusing(nl.partner, ns);
    {
        std::vector<std::uint32_t>& fill = rowFill_;
        resizeReusing(fill, n);
        std::copy_n(nl.offset.begin(), n, fill.begin());
        for (const auto& f : found)
            for (const auto& pr : f) nl.partner[fill[pr.first]++] = pr.second;
    }
    resizeReusing(nl.inter, ns);
    assignReusing(nl.history, ns * stride_, 0.0);
    assignReusing(nl.active, ns, std::uint8_t{0});
}

void DemSystem::carryPairHistory(const NeighborList& old, std::size_t oldRows)
{
    // Each slot's interaction, and the contact history of a pair that the old list held.
    const std::size_t n = p.size();
    const std::vector<std::uint32_t>& order = order_;
    const std::size_t nm = materials.size();
    bool missing = false;
#pragma omp parallel for schedule(static) reduction(|| : missing) if (n >= parallelMin)
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t oi = order[i];
        for (std::uint32_t s = nl.offset[i]; s < nl.offset[i + 1]; ++s) {
            const std::uint32_t j = nl.partner[s];
            const std::uint16_t it = ppInteraction_[p.material[i] * nm + p.material[j]];
            nl.inter[s] = it;
            if (it == kNoInteraction) {
                missing = true;
                continue;
            }
            // Carry the contact history over from the old list, where the pair
            // sat in the row of its lower old index (maybe the other way round).
            const std::uint32_t oj = order[j];
            if (oi >= oldRows || oj >= oldRows) continue;
            const std::uint32_t lo = std::min(oi, oj), hi = std::max(oi, oj);
            for (std::uint32_t q = old.offset[lo]; q < old.offset[lo + 1]; ++q)
                if (old.partner[q] == hi) {
                    const double* src = &old.history[static_cast<std::size_t>(q) * stride_];
                    double* dst = &nl.history[static_cast<std::size_t>(s) * stride_];
                    if (lo == oi) std::copy_n(src, stride_, dst);
                    else
                        for (int k = 0; k < stride_; ++k) dst[k] = antisym_[it][k] ? -src[k] : src[k];
                    nl.active[s] = old.active[q];
                    break;
                }
        }
    }
    if (missing) throw DemError("a particle-particle interaction is missing for a pair of materials present");
}

void DemSystem::flagNearWalls()
{
    // Walls a particle can reach before the next rebuild (it moves < skin).
    const std::size_t n = p.size();
    const std::size_t nw = walls.size();
    resizeReusing(wallNear_, n * nw);
    const double wallReach = interactions.maxReach() + skin;
#pragma omp parallel for schedule(static) if (n >= parallelMin)
    for (std::size_t i = 0; i < n; ++i) {
        p.xAtBuild[i] = p.x[i];
        for (std::size_t w = 0; w < nw; ++w) {
            Vec3 dir;
            wallNear_[i * nw + w] = wallDistance(w, p.x[i], dir) - p.radius[i] < wallReach;
        }
    }
}

} // namespace sinterbed::dem
