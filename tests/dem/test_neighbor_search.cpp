// Neighbour search at the granules' 40:1 size ratio (0.25-10 mm): the Verlet
// list must hold exactly the pairs a brute-force O(N^2) scan finds within the
// cut-off, and the hierarchical grid's candidate work per particle must not
// grow with N (no O(N^2) path hiding behind the large particles' big cells).
#include "dem_test_support.hpp"
#include "sinterbed/dem/neighbor/hierarchical_grid.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <algorithm>
#include <cstdio>
#include <numeric>
#include <random>
#include <set>
#include <utility>

using namespace sinterbed::dem;

namespace {

constexpr double kDmin = 0.25e-3, kDmax = 10e-3;

// Radii log-uniform in number between kDmin/2 and kDmax/2 (most particles are
// fine, a few are 40 times larger), centres uniform in a box sized for a solid
// fraction of about 0.3 (overlaps allowed: this tests geometry, not physics).
void fill(DemSystem& sys, std::size_t n, unsigned seed)
{
    std::mt19937_64 rng(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    std::vector<double> r(n);
    double vol = 0;
    for (auto& ri : r) {
        ri = 0.5 * kDmin * std::pow(kDmax / kDmin, u(rng));
        vol += 4.0 / 3.0 * M_PI * ri * ri * ri;
    }
    const double L = std::cbrt(vol / 0.3);
    sys.domainLo = Vec3(-kDmax, -kDmax, -kDmax);
    sys.domainHi = Vec3(L + kDmax, L + kDmax, L + kDmax);
    for (double ri : r) sys.addParticle(0, ri, Vec3(L * u(rng), L * u(rng), L * u(rng)));
}

std::set<std::pair<std::uint32_t, std::uint32_t>> listPairs(const DemSystem& sys)
{
    std::set<std::pair<std::uint32_t, std::uint32_t>> s;
    for (std::size_t i = 0; i < sys.nl.rows(); ++i)
        for (std::uint32_t q = sys.nl.offset[i]; q < sys.nl.offset[i + 1]; ++q) {
            const std::uint32_t j = sys.nl.partner[q];
            s.emplace(std::min<std::uint32_t>(i, j), std::max<std::uint32_t>(i, j));
        }
    return s;
}

// Rebuilds the list and compares it with a brute-force scan of all pairs within
// radii + skin; `count(i, j)` tallies the pairs of a kind the caller wants present.
struct BruteForceComparison {
    std::size_t listed = 0, expected = 0, missing = 0, counted = 0;
};
template <class Count>
BruteForceComparison compareWithBruteForce(DemSystem& sys, Count count)
{
    sys.rebuildNeighbors(); // also re-sorts the particles: compare on the sorted state
    const auto found = listPairs(sys);
    BruteForceComparison c;
    c.listed = found.size();
    const auto& p = sys.p;
    for (std::uint32_t i = 0; i < p.size(); ++i)
        for (std::uint32_t j = i + 1; j < p.size(); ++j) {
            const double cut = p.radius[i] + p.radius[j] + sys.skin;
            if ((p.x[j] - p.x[i]).squaredNorm() < cut * cut) {
                ++c.expected;
                c.missing += found.count({i, j}) == 0;
                c.counted += count(p.radius[i], p.radius[j]);
            }
        }
    return c;
}

} // namespace

TEST(NeighborSearch, FortyToOneSizeRatioListEqualsBruteForce)
{
    sinterbed::dem::testing::PairSetup setup;
    auto sys = sinterbed::dem::testing::makeSystem(setup);
    sys->skin = 0.25 * kDmin;
    fill(*sys, 4000, 7);
    const auto c = compareWithBruteForce(*sys, [](double a, double b) { return std::max(a, b) > 10 * std::min(a, b); });
    ASSERT_GT(c.expected, 2000u); // the set really has neighbours,
    ASSERT_GT(c.counted, 200u);   // many of them more than 10:1 in size
    std::printf("%zu pairs within the cut-off, %zu of them more than 10:1 in size\n", c.expected, c.counted);
    EXPECT_EQ(c.missing, 0u);
    EXPECT_EQ(c.listed, c.expected); // and nothing beyond the cut-off
}

TEST(NeighborSearch, CandidateWorkPerParticleDoesNotGrowWithN)
{
    // Same size distribution and solid fraction, 8x more particles: an O(N)
    // search examines about as many candidates per particle; an O(N^2) one 8x more.
    auto perParticle = [](std::size_t n) {
        sinterbed::dem::testing::PairSetup setup;
        auto sys = sinterbed::dem::testing::makeSystem(setup);
        fill(*sys, n, 11);
        HierarchicalGrid g;
        const double extra = 0.25 * kDmin;
        g.build(sys->p, sys->domainLo, sys->domainHi, extra);
        std::size_t visits = 0;
        for (std::uint32_t i = 0; i < sys->p.size(); ++i)
            g.forEachCandidate(i, sys->p.x[i], sys->p.radius[i] + extra, [&](std::uint32_t) { ++visits; });
        EXPECT_GE(g.levels(), 4); // 40:1 in radius needs several levels (cell size doubles per level)
        return static_cast<double>(visits) / static_cast<double>(n);
    };
    const double small = perParticle(16000), large = perParticle(128000);
    std::printf("candidates per particle: %.1f (N = 16000), %.1f (N = 128000)\n", small, large);
    EXPECT_LT(large / small, 1.3) << small << " vs " << large << " candidates per particle";
    EXPECT_LT(large, 0.001 * 128000); // nowhere near all pairs
}

// The rebuild skips the sort when the grid reports the particles already in
// spatial order. That report must be exact: false on shuffled particles, true
// once they are sorted, and then spatialOrder() must be the identity (it is a
// stable sort, so the skipped permutation would have changed nothing).
TEST(NeighborSearch, GridReportsSortedParticlesExactlyWhenItsOrderIsTheIdentity)
{
    sinterbed::dem::testing::PairSetup setup;
    auto sys = sinterbed::dem::testing::makeSystem(setup);
    fill(*sys, 5000, 23);
    const double extra = 0.25 * kDmin;
    HierarchicalGrid g;
    g.build(sys->p, sys->domainLo, sys->domainHi, extra);
    EXPECT_FALSE(g.coarseSorted()); // random placement: far from sorted
    std::vector<std::uint32_t> order;
    g.spatialOrder(order);
    std::vector<std::uint32_t> iota(order.size());
    std::iota(iota.begin(), iota.end(), 0u);
    ASSERT_NE(order, iota);
    sys->p.permute(order);
    g.build(sys->p, sys->domainLo, sys->domainHi, extra);
    EXPECT_TRUE(g.coarseSorted());
    g.spatialOrder(order);
    EXPECT_EQ(order, iota);
    // One particle moved to another coarse cell: unsorted again, and its order is not the identity.
    std::swap(sys->p.x[0], sys->p.x[sys->p.size() - 1]);
    g.build(sys->p, sys->domainLo, sys->domainHi, extra);
    EXPECT_FALSE(g.coarseSorted());
    g.spatialOrder(order);
    EXPECT_NE(order, iota);
}

// The coarsest level's z layers are the blocks the force pass shares between
// threads, and a pair within the cut-off must lie in one layer or two adjacent
// ones: so its cells are exactly the largest search size 2 r_max + extra, not
// the next doubling of the finest (which reaches up to twice that: here 0.5 mm
// fines with a 10 mm granule would get 16 mm cells for an 11.5 mm cut-off).
TEST(NeighborSearch, CoarsestCellIsTheLargestSearchSize)
{
    sinterbed::dem::testing::PairSetup setup;
    auto sys = sinterbed::dem::testing::makeSystem(setup);
    sys->domainLo = Vec3(-0.02, -0.02, -0.02);
    sys->domainHi = Vec3(0.1, 0.1, 0.1);
    sys->addParticle(0, 0.25e-3, Vec3(0.01, 0.01, 0.01));
    sys->addParticle(0, 5e-3, Vec3(0.05, 0.05, 0.05));
    const double extra = 1.5e-3;
    HierarchicalGrid g;
    g.build(sys->p, sys->domainLo, sys->domainHi, extra);
    ASSERT_EQ(g.levels(), 4); // 2 mm, 4 mm, 8 mm, then the coarse level
    EXPECT_DOUBLE_EQ(g.cellSize(0), 2 * 0.25e-3 + extra);
    EXPECT_DOUBLE_EQ(g.cellSize(2), 4 * (2 * 0.25e-3 + extra));
    EXPECT_DOUBLE_EQ(g.cellSize(3), 2 * 5e-3 + extra);
}

namespace {

struct StreamsResult {
    std::uint64_t rebuilds = 0;
    std::size_t contactsSeen = 0, wallContactsSeen = 0;
};

// Two streams crossing at 2 m/s (the relative motion is the worst case: the
// displacement box spans both) plus beads at rest, in a box of walls, on two
// threads with the threaded rebuild: after every step, every pair within the
// interaction's reach must be in the list and every particle touching a wall
// flagged near it, by brute force.
StreamsResult crossingStreams(const sinterbed::dem::testing::PairSetup& setup, double reach)
{
    auto sys = sinterbed::dem::testing::makeSystem(setup);
    const double L = 0.03, d = 2e-3;
    sys->skin = 0.25 * d;
    sys->dt = 2e-6;
    sys->parallelMin = 0;
    sys->domainLo = Vec3::Constant(-0.005);
    sys->domainHi = Vec3::Constant(L + 0.005);
    for (int k = 0; k < 3; ++k) {
        sys->walls.push_back(std::make_unique<PlaneWall>(0, Vec3::Zero(), Vec3::Unit(k)));
        sys->walls.push_back(std::make_unique<PlaneWall>(0, Vec3::Constant(L), -Vec3::Unit(k)));
    }
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    // 600 of the 12^3 sites of a 2.5 mm lattice, jittered, radii 0.6-1 mm: no overlaps at the start.
    std::vector<int> sites(12 * 12 * 12);
    std::iota(sites.begin(), sites.end(), 0);
    std::shuffle(sites.begin(), sites.end(), rng);
    for (int k = 0; k < 600; ++k) {
        const double r = 0.5 * d * (0.6 + 0.4 * u(rng));
        const int c = sites[k];
        const Vec3 x = (Vec3(c % 12, (c / 12) % 12, c / 144) + Vec3::Constant(0.5)) * 2.5e-3 +
                       Vec3(u(rng) - 0.5, u(rng) - 0.5, u(rng) - 0.5) * 0.4e-3;
        const double vx = k % 3 == 0 ? 1.0 : (k % 3 == 1 ? -1.0 : 0.0);
        sys->addParticle(0, r, x, Vec3(vx, 0.1 * (u(rng) - 0.5), 0.1 * (u(rng) - 0.5)));
    }
    StreamsResult res;
    const int saved = omp_get_max_threads();
    omp_set_num_threads(2);
    for (int s = 0; s < 3000; ++s) {
        sys->step();
        const auto listed = listPairs(*sys);
        const auto& p = sys->p;
        std::size_t missing = 0, missingWalls = 0;
        for (std::uint32_t i = 0; i < p.size(); ++i) {
            for (std::uint32_t j = i + 1; j < p.size(); ++j) {
                const double rs = p.radius[i] + p.radius[j] + reach;
                if ((p.x[j] - p.x[i]).squaredNorm() < rs * rs) {
                    ++res.contactsSeen;
                    missing += listed.count({i, j}) == 0;
                }
            }
            for (std::size_t w = 0; w < sys->walls.size(); ++w) {
                Vec3 n;
                if (sys->walls[w]->distance(p.x[i], n) < p.radius[i] + reach) {
                    ++res.wallContactsSeen;
                    missingWalls += !sys->nearWall(i, w);
                }
            }
        }
        if (missing + missingWalls > 0) {
            ADD_FAILURE() << "step " << s << ": " << missing << " pairs within reach not in the list, " << missingWalls
                          << " wall contacts of particles not flagged near the wall";
            break;
        }
    }
    omp_set_num_threads(saved);
    res.rebuilds = sys->rebuilds;
    return res;
}

} // namespace

TEST(NeighborSearch, ListHoldsEveryContactBetweenRebuilds)
{
    // The list is rebuilt only when two particles may have closed the skin
    // between them (the box around all displacements since the build has a
    // diagonal beyond the skin) or one may have reached a wall (it moved a
    // whole skin). Checked with a law without reach and with one that attracts
    // up to 0.2 mm beyond contact (the list's cut-off is radii + reach + skin).
    sinterbed::dem::testing::PairSetup plain;
    plain.mu = 0.0;
    sinterbed::dem::testing::PairSetup cohesive = plain;
    cohesive.adhesion = "linear-cohesion";
    cohesive.adhesionParams.set("pull_off_force", 1e-4);
    cohesive.adhesionParams.set("pull_off_distance", 0.2e-3);
    for (const auto& [setup, reach] : {std::pair{plain, 0.0}, std::pair{cohesive, 0.2e-3}}) {
        const StreamsResult r = crossingStreams(setup, reach);
        std::printf("reach %.1f mm: %llu rebuilds in 3000 steps; %zu pair and %zu wall contact-steps checked\n",
                    reach * 1e3, static_cast<unsigned long long>(r.rebuilds), r.contactsSeen, r.wallContactsSeen);
        EXPECT_GT(r.contactsSeen, 1000u);   // the streams really collide,
        EXPECT_GT(r.wallContactsSeen, 100u); // and reach the walls,
        EXPECT_GT(r.rebuilds, 10u);          // the lists really expire,
        EXPECT_LT(r.rebuilds, 600u);         // and live several steps each
    }
}

TEST(NeighborSearch, HashedCoarseLevelListEqualsBruteForce)
{
    // A few hundred coarse particles in a cluster inside a large domain: the
    // coarsest level's dense cell array would be mostly empty, so it is hashed,
    // and its same-level search skips the cells before a particle's own (the
    // half shell) in the hashed branch too. Fines among them fill the finer levels.
    sinterbed::dem::testing::PairSetup setup;
    auto sys = sinterbed::dem::testing::makeSystem(setup);
    sys->skin = 0.25e-3;
    sys->domainLo = Vec3::Constant(-0.5);
    sys->domainHi = Vec3::Constant(0.5);
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (int k = 0; k < 400; ++k) sys->addParticle(0, 5e-3, Vec3(u(rng), u(rng), u(rng)) * 0.1);
    for (int k = 0; k < 3000; ++k) sys->addParticle(0, 0.25e-3, Vec3(u(rng), u(rng), u(rng)) * 0.1);
    const auto c = compareWithBruteForce(*sys, [](double a, double b) { return a > 1e-3 && b > 1e-3; });
    ASSERT_GT(c.counted, 200u); // coarse-coarse pairs: the half-shell search's own
    EXPECT_EQ(c.missing, 0u);
    EXPECT_EQ(c.listed, c.expected);
}

TEST(NeighborSearch, RigidlyMovingCloudRebuildsOncePerSkinTravelled)
{
    // Particles that all move alike never approach each other, so only the
    // rule kept for the walls' sake (one particle moved a whole skin) expires
    // the list: a cloud translating at v rebuilds every skin / (v dt) steps, not
    // every half skin as a rule based on the largest displacement alone would.
    sinterbed::dem::testing::PairSetup setup;
    auto sys = sinterbed::dem::testing::makeSystem(setup);
    const double d = 1e-3, v = 1.0;
    sys->skin = 0.25 * d;
    sys->dt = 1e-6;
    sys->domainLo = Vec3::Constant(-0.05);
    sys->domainHi = Vec3::Constant(0.05);
    for (int i = 0; i < 5; ++i)
        for (int j = 0; j < 5; ++j)
            for (int k = 0; k < 5; ++k) sys->addParticle(0, 0.5 * d, Vec3(i, j, k) * (1.1 * d), Vec3(v, 0.0, 0.0));
    const int steps = 5000;
    sys->step(); // the first list build
    const auto first = sys->rebuilds;
    for (int s = 1; s < steps; ++s) sys->step();
    // every 250 steps (the drift's rounding puts the trigger at step 250 or 251): 19 in 4,999 steps
    const double perSkin = sys->skin / (v * sys->dt);
    const auto rebuilds = static_cast<double>(sys->rebuilds - first);
    EXPECT_GE(rebuilds, std::floor((steps - 1) / (perSkin + 1)));
    EXPECT_LE(rebuilds, std::ceil((steps - 1) / perSkin));
}

// A re-sort moves the particles to new indices; each one's wall contacts (spring
// history and active flag, per wall) must move with it, and nothing may be left
// behind at its old index. Every (particle, wall) entry gets values that name
// the particle's id and the wall, so where each one landed can be checked.
TEST(NeighborSearch, WallContactsFollowTheirParticleThroughAResort)
{
    sinterbed::dem::testing::PairSetup s;
    auto sys = sinterbed::dem::testing::makeSystem(s);
    sys->walls.push_back(std::make_unique<PlaneWall>(0, Vec3(0, 0, 0), Vec3(0, 0, 1)));
    sys->walls.push_back(std::make_unique<PlaneWall>(0, Vec3(0, 0, 0), Vec3(0, 1, 0)));
    sys->domainLo = Vec3(-0.1, -0.1, -0.1);
    sys->domainHi = Vec3(0.5, 0.1, 0.1);
    const double r = 1e-3;
    const std::size_t n = 300;
    std::vector<Vec3> x0;
    for (std::size_t k = 0; k < n; ++k) {
        x0.emplace_back(0.002 + 3 * r * double(k), r, r); // a row touching both planes
        sys->addParticle(0, r, x0.back());
    }
    sys->rebuildNeighbors();
    const std::size_t nw = sys->walls.size(), st = static_cast<std::size_t>(sys->historyStride());
    ASSERT_EQ(sys->wallHistory.size(), n * nw * st);
    // active contacts carry a history, ended ones none; every third entry is active
    auto expectedActive = [](std::uint32_t id, std::size_t w) { return (id + w) % 3 == 0; };
    auto expectedHistory = [&](std::uint32_t id, std::size_t w, std::size_t q) {
        return expectedActive(id, w) ? 1e-6 * (1 + id) + 1e-9 * double(w * st + q) : 0.0;
    };
    // each particle's values as set, by id: computed once (a compiler may contract the formula
    // into a fused multiply-add in one place and not in another)
    std::vector<double> setById(n * nw * st);
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t w = 0; w < nw; ++w) {
            sys->wallActive[i * nw + w] = expectedActive(sys->p.id[i], w);
            for (std::size_t q = 0; q < st; ++q) {
                const double h = expectedHistory(sys->p.id[i], w, q);
                sys->wallHistory[(i * nw + w) * st + q] = h;
                setById[(sys->p.id[i] * nw + w) * st + q] = h;
            }
        }
    // the row reversed: the spatial order, and so every particle's index, changes
    for (std::size_t i = 0; i < n; ++i) sys->p.x[i] = x0[n - 1 - sys->p.id[i]];
    sys->requestRebuild();
    sys->rebuildNeighbors();
    std::size_t moved = 0;
    for (std::size_t i = 0; i < n; ++i) {
        const std::uint32_t id = sys->p.id[i];
        moved += id != i;
        for (std::size_t w = 0; w < nw; ++w) {
            EXPECT_EQ(sys->wallActive[i * nw + w], expectedActive(id, w) ? 1 : 0) << "particle " << id << " wall " << w;
            for (std::size_t q = 0; q < st; ++q)
                EXPECT_EQ(sys->wallHistory[(i * nw + w) * st + q], setById[(id * nw + w) * st + q])
                    << "particle " << id << " wall " << w << " component " << q;
        }
    }
    EXPECT_GT(moved, n / 2); // the re-sort did move them
}
