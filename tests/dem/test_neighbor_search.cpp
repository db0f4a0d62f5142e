// Neighbour search at the granules' 40:1 size ratio (0.25-10 mm): the Verlet
// list must hold exactly the pairs a brute-force O(N^2) scan finds within the
// cut-off, and the hierarchical grid's candidate work per particle must not
// grow with N (no O(N^2) path hiding behind the large particles' big cells).
#include "dem_test_support.hpp"
#include "sinterbed/dem/neighbor/hierarchical_grid.hpp"

#include <gtest/gtest.h>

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

} // namespace

TEST(NeighborSearch, FortyToOneSizeRatioListEqualsBruteForce)
{
    sinterbed::dem::testing::PairSetup setup;
    auto sys = sinterbed::dem::testing::makeSystem(setup);
    sys->skin = 0.25 * kDmin;
    fill(*sys, 4000, 7);
    sys->rebuildNeighbors(); // also re-sorts the particles: compare on the sorted state
    const auto found = listPairs(*sys);
    std::size_t expected = 0, missing = 0, disparate = 0;
    const auto& p = sys->p;
    for (std::uint32_t i = 0; i < p.size(); ++i)
        for (std::uint32_t j = i + 1; j < p.size(); ++j) {
            const double cut = p.radius[i] + p.radius[j] + sys->skin;
            if ((p.x[j] - p.x[i]).squaredNorm() < cut * cut) {
                ++expected;
                missing += found.count({i, j}) == 0;
                disparate += std::max(p.radius[i], p.radius[j]) > 10 * std::min(p.radius[i], p.radius[j]);
            }
        }
    ASSERT_GT(expected, 2000u); // the set really has neighbours,
    ASSERT_GT(disparate, 200u); // many of them more than 10:1 in size
    std::printf("%zu pairs within the cut-off, %zu of them more than 10:1 in size\n", expected, disparate);
    EXPECT_EQ(missing, 0u);
    EXPECT_EQ(found.size(), expected); // and nothing beyond the cut-off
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
        for (std::uint32_t i = 0; i < sys->p.size(); ++i) g.forEachCandidate(i, sys->p.x[i], [&](std::uint32_t) { ++visits; });
        EXPECT_GE(g.levels(), 4); // 40:1 in radius needs several levels (cell size doubles per level)
        return static_cast<double>(visits) / static_cast<double>(n);
    };
    const double small = perParticle(16000), large = perParticle(128000);
    std::printf("candidates per particle: %.1f (N = 16000), %.1f (N = 128000)\n", small, large);
    EXPECT_LT(large / small, 1.3) << small << " vs " << large << " candidates per particle";
    EXPECT_LT(large, 0.001 * 128000); // nowhere near all pairs
}

TEST(NeighborSearch, ListHoldsEveryContactBetweenRebuilds)
{
    // The list is rebuilt only when two particles may have closed the skin
    // between them (the box around all displacements since the build has a
    // diagonal beyond the skin) or one may have reached a wall (it moved a
    // whole skin). Two streams crossing at 2 m/s (the relative motion is the
    // worst case: the box spans both) plus beads at rest, in a box of walls:
    // after every step, every touching pair must be in the list and every
    // particle touching a wall flagged near it, by brute force.
    sinterbed::dem::testing::PairSetup setup;
    setup.mu = 0.0;
    auto sys = sinterbed::dem::testing::makeSystem(setup);
    const double L = 0.03, d = 2e-3;
    sys->skin = 0.25 * d;
    sys->dt = 2e-6;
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
    std::size_t contactsSeen = 0, wallContactsSeen = 0;
    const int steps = 3000;
    for (int s = 0; s < steps; ++s) {
        sys->step();
        const auto listed = listPairs(*sys);
        const auto& p = sys->p;
        std::size_t missing = 0, missingWalls = 0;
        for (std::uint32_t i = 0; i < p.size(); ++i) {
            for (std::uint32_t j = i + 1; j < p.size(); ++j) {
                const double rs = p.radius[i] + p.radius[j];
                if ((p.x[j] - p.x[i]).squaredNorm() < rs * rs) {
                    ++contactsSeen;
                    missing += listed.count({i, j}) == 0;
                }
            }
            for (std::size_t w = 0; w < sys->walls.size(); ++w) {
                Vec3 n;
                if (sys->walls[w]->distance(p.x[i], n) < p.radius[i]) {
                    ++wallContactsSeen;
                    missingWalls += !sys->nearWall(i, w);
                }
            }
        }
        ASSERT_EQ(missing, 0u) << "step " << s << ": touching pairs not in the list";
        ASSERT_EQ(missingWalls, 0u) << "step " << s << ": wall contacts of particles not flagged near the wall";
    }
    std::printf("%llu rebuilds in %d steps; %zu pair and %zu wall contact-steps checked\n",
                static_cast<unsigned long long>(sys->rebuilds), steps, contactsSeen, wallContactsSeen);
    EXPECT_GT(contactsSeen, 1000u); // the streams really collide,
    EXPECT_GT(wallContactsSeen, 100u); // and reach the walls,
    EXPECT_GT(sys->rebuilds, 10u);     // the lists really expire,
    EXPECT_LT(sys->rebuilds, steps / 5u); // and live several steps each
}

TEST(NeighborSearch, RigidlyMovingCloudRebuildsOncePerSkinTravelled)
{
    // Particles that all move alike never approach each other, so only the
    // walls' margin (a full skin) expires the list: a cloud translating at v
    // rebuilds every skin / (v dt) steps, not every half skin as a rule based
    // on the largest single displacement would.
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
    const double perSkin = sys->skin / (v * sys->dt); // 250 steps
    const double expected = (steps - 1) / perSkin;   // 19.996
    EXPECT_NEAR(static_cast<double>(sys->rebuilds - first), expected, 1.0);
}
