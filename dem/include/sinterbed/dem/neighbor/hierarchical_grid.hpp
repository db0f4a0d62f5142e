// Hierarchical linked-cell grid (Ogarko & Luding 2012): particles are binned
// in levels whose cell size doubles from level to level, each particle in the
// finest level whose cells are at least its search size 2 r + extra. A pair
// is found once: inside a level from the lower index, across levels from the
// finer (smaller) particle, which scans the 27 cells around it in each
// coarser level. Cost stays O(N) for any size ratio (40:1 here). Levels whose
// dense cell array would be large relative to their population are hashed.
#pragma once
#include "sinterbed/dem/particles.hpp"

#include <unordered_map>
#include <vector>

namespace sinterbed::dem {

class HierarchicalGrid {
public:
    /// Bin all particles; `extra` is added to the sum of radii (skin + reach).
    /// The grid keeps its arrays from one build to the next (a rebuild every few
    /// steps would otherwise fault fresh pages in each time).
    /// threads > 1: the per-particle cell keys are computed by that many OpenMP threads.
    void build(const ParticleStore& p, const Vec3& lo, const Vec3& hi, double extra, int threads = 1);

    /// Particle order by cell of the coarsest level, z slowest (stable): nearby
    /// particles get nearby indices, and each z layer of coarse cells is one
    /// contiguous index range.
    void spatialOrder(std::vector<std::uint32_t>& order);
    /// After sorting by spatialOrder() and rebuilding: first index of each
    /// coarse z layer (plus n at the end). A pair within the cut-off lies in
    /// the same or adjacent layers, since the coarse cell holds the largest cut-off.
    /// layerIds, if given, receives the coarse z index of each layer returned.
    std::vector<std::uint32_t> layerStarts(std::vector<std::uint32_t>* layerIds = nullptr) const;
    /// Whether the last build() found the particles already in spatialOrder()
    /// (no particle changed coarse cell since they were sorted): then that
    /// order is the identity, since the sort is stable.
    bool coarseSorted() const { return coarseSorted_; }

    /// Calls f(j) for every candidate partner j of particle i (each pair once overall):
    /// every j of the cells that the box xi +- (ri + r_max of the level + extra) touches,
    /// ri + extra given as `reach` (a coarse level's 27 cells around a fine particle
    /// span several coarse diameters; the box touches 8 of them at most).
    template <class F>
    void forEachCandidate(std::uint32_t i, const Vec3& xi, double reach, F&& f) const;

    int levels() const { return static_cast<int>(levels_.size()); }
    std::size_t memoryBytes() const; ///< bytes held by the grid's arrays (hashed levels' maps estimated)
    double cellSize(int l) const { return levels_[l].h; }

private:
    struct Level {
        double h = 0;
        double rmax = 0; ///< largest radius of its members
        Eigen::Vector3d origin;
        long nx = 1, ny = 1, nz = 1;
        bool dense = true;
        std::vector<std::uint32_t> members;   // particle indices, cell-sorted
        std::vector<std::uint32_t> cellStart; // dense: ncells+1
        std::unordered_map<std::uint64_t, std::pair<std::uint32_t, std::uint32_t>> cells; // sparse: key -> [b,e)
        void coords(const Vec3& x, long& ix, long& iy, long& iz) const;
        std::uint64_t key(long ix, long iy, long iz) const { return (static_cast<std::uint64_t>(iz) * ny + iy) * nx + ix; }
    };
    /// Each particle's level, every level's population (count) and cells.
    void sizeLevels(const ParticleStore& p, const Vec3& lo, const Vec3& hi, double extra,
                    std::vector<std::size_t>& count);
    /// Level l's members in cell order: a counting sort (dense) or a sort by key (hashed).
    void binLevel(int l, std::size_t count);
    std::vector<Level> levels_;
    std::vector<std::uint8_t> levelOf_;
    std::vector<std::uint64_t> coarseKey_;
    std::vector<std::uint64_t> key_;   // build's cell key of each particle in its level
    std::vector<std::uint32_t> count_; // counting-sort scratch (build and spatialOrder)
    // Built on particles in spatialOrder(): in the coarsest level a cell with a
    // lower key holds only lower indices, so a same-level search skips them.
    bool coarseSorted_ = false;
};

template <class F>
void HierarchicalGrid::forEachCandidate(std::uint32_t i, const Vec3& xi, double reach, F&& f) const
{
    const int li = levelOf_[i];
    for (int l = li; l < static_cast<int>(levels_.size()); ++l) {
        const Level& L = levels_[l];
        if (L.members.empty()) continue;
        long ix, iy, iz;
        L.coords(xi, ix, iy, iz);
        // The cells the search box touches: within i's own cell and its 26 neighbours,
        // since the cell is at least 2 r_max + extra >= the box's half width.
        const Vec3 w = Vec3::Constant(reach + L.rmax);
        long ax, ay, az, bx, by, bz;
        L.coords(xi - w, ax, ay, az);
        L.coords(xi + w, bx, by, bz);
        ax = std::max(ax, ix - 1), ay = std::max(ay, iy - 1), az = std::max(az, iz - 1);
        bx = std::min(bx, ix + 1), by = std::min(by, iy + 1), bz = std::min(bz, iz + 1);
        const bool same = (l == li);
        // Half shell: the cells before i's own (in key order) hold only j < i.
        const bool half = same && coarseSorted_ && l + 1 == static_cast<int>(levels_.size());
        for (long z = half ? std::max(az, iz) : az; z <= bz; ++z)
            for (long y = half && z == iz ? std::max(ay, iy) : ay; y <= by; ++y) {
                const long x0 = half && z == iz && y == iy ? std::max(ax, ix) : ax;
                const long x1 = bx;
                if (L.dense) {
                    // the three cells along x are contiguous in memory
                    const std::uint32_t b = L.cellStart[L.key(x0, y, z)], e = L.cellStart[L.key(x1, y, z) + 1];
                    for (std::uint32_t k = b; k < e; ++k) {
                        const std::uint32_t j = L.members[k];
                        if (!same || j > i) f(j);
                    }
                } else {
                    for (long x = x0; x <= x1; ++x) {
                        auto it = L.cells.find(L.key(x, y, z));
                        if (it == L.cells.end()) continue;
                        for (std::uint32_t k = it->second.first; k < it->second.second; ++k) {
                            const std::uint32_t j = L.members[k];
                            if (!same || j > i) f(j);
                        }
                    }
                }
            }
    }
}

} // namespace sinterbed::dem
