// DemSystem's fused force loop for the common hertz + history interaction
// (see dem/README.md "Fused force loop").
#include "sinterbed/dem/system.hpp"
#include "sinterbed/dem/contact/hertz_history.hpp"
#include "system_wall_distance.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace sinterbed::dem {
namespace {
// Rows whose touching pairs share one pass of square roots and divisions
// (about 80 pairs: ten AVX-512 vectors), small enough for the scratch to stay in L1.
constexpr std::uint32_t kFusedGroupRows = 32;
} // namespace

// Fused force loop for hertz + history: per row i, its pair contacts then its wall contacts, each
// one detected, evaluated and applied to both partners at once. Every particle receives the same
// contributions in the same order as in forceChunk (its block's rows before i as partner j, then
// its own row, then its walls; then the block below's, added after the pass), and every contact's
// arithmetic is that of the laws except that a sphere pair's two spin terms and two torques each
// share one cross product (its contact point lies on the normal), so the result equals the generic
// path's to rounding (tested) and is bit-identical for any thread count. i's force and torque stay
// in registers during its row (no later row of the block touches them).
void DemSystem::forceChunkHertzHistory(std::uint32_t i0, std::uint32_t i1, double& maxRatio)
{
    if (uniform_ && uniformFastPath) forceChunkHertzHistoryOf<true>(i0, i1, maxRatio);
    else forceChunkHertzHistoryOf<false>(i0, i1, maxRatio);
}

template <bool Uniform>
void DemSystem::forceChunkHertzHistoryOf(std::uint32_t i0, std::uint32_t i1, double& maxRatio)
{
    // A uniform bed's R* and m* are those of any pair, by the same arithmetic.
    const double uR = uniformRadius_, uM = uniformMass_;
    const double uREff = uR * uR / (uR + uR), uMEff = uM * uM / (uM + uM);
    const Vec3* x = p.x.data();
    const Vec3* v = p.v.data();
    const Vec3* w = p.w.data();
    Vec3* f = p.f.data();
    Vec3* tq = p.t.data();
    Vec3* fAbove = belowForce_.data(); // what the block above receives from this one
    Vec3* tAbove = belowTorque_.data();
    const double* rad = p.radius.data();
    const double* mass = p.mass.data();
    const std::uint16_t* mat = p.material.data();
    const std::uint32_t* offset = nl.offset.data();
    const std::uint32_t* partner = nl.partner.data();
    const std::uint16_t* inter = nl.inter.data();
    std::uint8_t* active = nl.active.data();
    double* hist = nl.history.data();
    double* wHist = wallHistory.data();
    std::uint8_t* wActive = wallActive.data();
    const std::uint8_t* wNear = wallNear_.data();
    const HertzHistoryCoefficients* co = hhCoeffs_.data();
    const std::size_t stride = static_cast<std::size_t>(stride_);
    const std::size_t nw = walls.size();
    const double h = dt;
    const Vec3 zero = Vec3::Zero();
    double mr = maxRatio;
    // Scratch of a group's touching pairs (slot, |d|^2, rj, ri, then 1/|d|,
    // overlap, sqrt(R* overlap)) and where each row's pairs start: a few kB that
    // stay in L1.
    static thread_local std::vector<std::uint32_t> touching, rowFirst;
    static thread_local std::vector<double> scratch;
    for (std::uint32_t g0 = i0; g0 < i1; g0 += kFusedGroupRows) {
        const std::uint32_t g1 = std::min<std::uint32_t>(i1, g0 + kFusedGroupRows);
        // Pass 1 over the group's rows, branch-free: which slots touch (the test is
        // unpredictable, so it selects instead of branching); retire the contacts
        // that ended (rare, hence a predictable branch).
        const std::size_t groupSlots = offset[g1] - offset[g0];
        if (touching.size() < groupSlots) {
            touching.resize(groupSlots);
            scratch.resize(6 * groupSlots); // six arrays of cap each, below
        }
        if (rowFirst.size() < kFusedGroupRows + 1) rowFirst.resize(kFusedGroupRows + 1);
        std::uint32_t* tch = touching.data();
        std::uint32_t* first = rowFirst.data();
        const std::size_t cap = touching.size();
        double* sd2 = scratch.data();
        double* srj = sd2 + cap;
        double* sri = srj + cap;
        double* sInv = sri + cap;
        double* sDelta = sInv + cap;
        double* sSqrtRd = sDelta + cap;
        std::uint32_t nt = 0;
        for (std::uint32_t i = g0; i < g1; ++i) {
            first[i - g0] = nt;
            const Vec3 xi = x[i];
            const double ri = Uniform ? uR : rad[i];
            for (std::uint32_t s = offset[i], s1 = offset[i + 1]; s < s1; ++s) {
                const std::uint32_t j = partner[s];
                const Vec3 d = x[j] - xi;
                const double rj = Uniform ? uR : rad[j];
                const double rsum = rj + ri; // reach is 0 for these laws
                const double d2 = d.squaredNorm();
                const bool touch = d2 < rsum * rsum;
                tch[nt] = s;
                sd2[nt] = d2;
                if constexpr (!Uniform) {
                    srj[nt] = rj;
                    sri[nt] = ri;
                }
                nt += touch;
                if (!touch & (active[s] != 0)) {
                    active[s] = 0;
                    std::fill_n(hist + s * stride, stride, 0.0);
                }
            }
        }
        first[g1 - g0] = nt;
        // The touching pairs' square roots and divisions, for the whole group at
        // once: independent of each other, so they fill the vector lanes (a row
        // alone has about 2.6, fewer than a vector's) instead of each one stalling
        // its contact. The same operations as the laws', in their order.
#pragma omp simd
        for (std::uint32_t k = 0; k < nt; ++k) {
            const double dist = std::sqrt(sd2[k]);
            const double rj = Uniform ? uR : srj[k], ri = Uniform ? uR : sri[k];
            const double delta = (rj + ri) - dist;
            const double rEff = Uniform ? uREff : ri * rj / (ri + rj);
            // delta >= 0: |d|^2 < rsum^2 and the square root is correctly rounded
            const double sqrtRd = std::sqrt(rEff * delta);
            sInv[k] = 1.0 / dist;
            sDelta[k] = delta;
            sSqrtRd[k] = sqrtRd;
        }
        // Pass 2, row by row: the touching pairs in slot order, then the walls.
        for (std::uint32_t i = g0; i < g1; ++i) {
            const Vec3 xi = x[i], vi = v[i], wi = w[i];
            const double ri = Uniform ? uR : rad[i], mi = Uniform ? uM : mass[i];
            Vec3 fi = f[i], ti = tq[i];
            for (std::uint32_t k = first[i - g0], ke = first[i - g0 + 1]; k < ke; ++k) {
                const std::uint32_t s = tch[k];
                const std::uint32_t j = partner[s];
                const Vec3 d = x[j] - xi;
                const double rj = Uniform ? uR : srj[k];
                const Vec3 n = d * sInv[k];
                const double delta = sDelta[k];
                // Contact point at ai n from i and -aj n from j: the two spins' contributions
                // share one cross product, and so do the two torques below.
                const double ai = ri - 0.5 * delta, aj = rj - 0.5 * delta;
                const Vec3 vrel = vi - v[j] + (ai * wi + aj * w[j]).cross(n);
                const double vn = vrel.dot(n);
                const Vec3 vt = vrel - vn * n;
                // overlap ratio for the blow-up check; the division only when it may be a new maximum
                const double rmin = std::min(ri, rj);
                if (delta > mr * rmin) mr = std::max(mr, delta / rmin);
                const double mEff = Uniform ? uMEff : mi * mass[j] / (mi + mass[j]);
                const HertzHistoryCoefficients& c = co[Uniform ? uniformInteraction_ : inter[s]];
                const double sqrtRd = sSqrtRd[k];
                const Vec3 F = hertzHistoryForceAt(c, delta, sqrtRd, hertzDampingRoot(c, sqrtRd, mEff), vn, vt, n,
                                                   hist + s * stride, h);
                const Vec3 nxF = n.cross(F);
                fi += F;
                ti += ai * nxF;
                const bool own = j < i1; // else j is in the block above
                (own ? f : fAbove)[j] -= F;
                (own ? tq : tAbove)[j] += aj * nxF;
                active[s] = 1;
            }
            for (std::size_t k = 0; k < nw; ++k) {
                const std::size_t ws = static_cast<std::size_t>(i) * nw + k;
                if (!wNear[ws]) continue;
                Vec3 n;
                const double dist = wallDistance(k, xi, n);
                const double delta = ri - dist;
                double* hs = wHist + ws * stride;
                if (delta <= 0.0) { // reach is 0 for these laws
                    if (wActive[ws]) {
                        wActive[ws] = 0;
                        std::fill_n(hs, stride, 0.0);
                    }
                    continue;
                }
                const Vec3 ci = (ri - 0.5 * delta) * n;
                const Vec3 vrel = vi + wi.cross(ci);
                const double vn = vrel.dot(n);
                const Vec3 vt = vrel - vn * n;
                if (delta > mr * ri) mr = std::max(mr, delta / ri);
                const Vec3 F = hertzHistoryForce(co[wallInteraction_[k][mat[i]]], delta, ri, mi, vn, vt, n, hs, h);
                fi += F;
                ti += ci.cross(F) + zero;
                wActive[ws] = 1;
            }
            f[i] = fi;
            tq[i] = ti;
        }
    }
    maxRatio = mr;
}

} // namespace sinterbed::dem
