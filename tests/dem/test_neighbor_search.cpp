// Neighbour search at the granules' 40:1 size ratio (0.25-10 mm): the Verlet
// list must hold exactly the pairs a brute-force O(N^2) scan finds within the
// cut-off, and the hierarchical grid's candidate work per particle must not
// grow with N (no O(N^2) path hiding behind the large particles' big cells).
#include "dem_test_support.hpp"
#include "sinterbed/dem/neighbor/hierarchical_grid.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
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
