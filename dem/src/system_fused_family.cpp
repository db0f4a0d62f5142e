// DemSystem's fused force loop for the contact family (contact_family.hpp):
// normal linear-size or linear-hysteretic (the sinter granules' models) or
// hertz, tangential history,
// rolling constant-torque, elastic-plastic or none, adhesion force-fraction or
// none (dem/README.md "Fused force loop").
#include "sinterbed/dem/system.hpp"
#include "sinterbed/dem/contact/history_rotation.hpp"
#include "system_wall_distance.hpp"

#include <algorithm>
#include <type_traits>
#include <cmath>
#include <vector>

namespace sinterbed::dem {
namespace {
// Rows whose touching pairs share one pass of square roots and divisions,
// small enough for the scratch to stay in L1.
constexpr std::uint32_t kFusedGroupRows = 32;

// The pair terms of the normal and tangential springs and dashpots that do not
// depend on the contact's motion (taken for a whole group at once, off each
// contact's critical path): kn, kt, gt and the normal dashpot gn, with
// Fn = kn delta + gn vn, in the laws' order of operations.
struct PairStiffness {
    double k, kt, gt, dashpot;
};

// linear-size: kn = K R* (or a given k), kt = ratio kn, gt = damping sqrt(m* kt),
// gn = 2 beta sqrt(m* kn) (linear_spring_dashpot.cpp); linear-hysteretic: the same
// loading spring K1 with beta = 0
inline PairStiffness linearStiffness(const LinearCoefficients& c, double mEff, double rEff)
{
    const double k = c.stiffness(mEff, rEff);
    const double kt = c.ktRatio * k;
    return {k, kt, linearTangentialDamping(c, kt, mEff), 2.0 * c.beta * std::sqrt(mEff * k)};
}

// hertz: Sn = 2 E* sqrt(R* delta), kn = 2/3 Sn, kt = 8 G* sqrt(R* delta),
// gn = damp sqrt(Sn m*), gt = sqrt(4 G*/E*) gn (hertz_mindlin.cpp); delta > 0
inline PairStiffness hertzStiffness(const HertzHistoryCoefficients& c, double mEff, double rEff, double delta)
{
    const double sqrtRd = std::sqrt(rEff * delta);
    const double Sn = 2.0 * c.E * sqrtRd;
    const double gn = c.damp * std::sqrt(Sn * mEff);
    return {(2.0 / 3.0) * Sn, 8.0 * c.G * sqrtRd, c.shearRatio * gn, gn};
}

// One contact's force on i, torque of rolling resistance and updated springs,
// by the laws' arithmetic (contact_family.hpp, tangentialSpringForce).
// delta > 0 or, for an adhesive gap, delta <= 0 (no spring, no friction).
// The history record h: [d_max (hysteretic)][tangential spring][rolling spring].
template <FamilyNormal Normal, FamilyRolling Rolling, bool Adhesion>
inline __attribute__((always_inline)) Vec3 familyForce(const ContactFamilyCoefficients& c, const PairStiffness& st,
                                                       double delta, double rEff, double mi, double mj, double vn,
                                                       const Vec3& vt, const Vec3& wr, const Vec3& n, double* h,
                                                       double dt, Vec3& mr)
{
    constexpr int kNormalHistory = Normal == FamilyNormal::Hysteretic ? 1 : 0;
    double* ht = h + kNormalHistory;
    const double fadh = Adhesion ? c.adhesion.force(delta, mi, mj) : 0.0;
    if (delta <= 0.0) {
        if constexpr (kNormalHistory == 1) h[0] = 0.0;
        ht[0] = ht[1] = ht[2] = 0.0;
        if constexpr (Rolling == FamilyRolling::ElasticPlastic) ht[3] = ht[4] = ht[5] = 0.0;
        mr = Vec3::Zero();
        return (fadh - 0.0) * n + Vec3::Zero();
    }
    double fn, kn;
    if constexpr (Normal == FamilyNormal::Hysteretic) {
        fn = hystereticNormalForce(c.stiffening, st.k, delta, h[0], kn);
    } else {
        fn = st.k * delta + st.dashpot * vn;
        kn = st.k;
    }
    const Vec3 ft = tangentialSpringForce(st.kt, st.gt, c.mu, fn, vt, n, ht, dt);
    if constexpr (Rolling == FamilyRolling::ConstantTorque) mr = constantRollingTorque(c.mur, rEff, fn, wr, n);
    else if constexpr (Rolling == FamilyRolling::ElasticPlastic)
        mr = elasticPlasticRollingTorque(c.mur, c.rollingDamping, kn, rEff, fn, wr, n, ht + 3, dt);
    else mr = Vec3::Zero();
    return (fadh - fn) * n + ft;
}
} // namespace

void DemSystem::forceChunkFamily(std::uint32_t i0, std::uint32_t i1, double& maxRatio)
{
    auto pick = [&](auto normal, auto rolling) {
        constexpr FamilyNormal N = decltype(normal)::value;
        constexpr FamilyRolling R = decltype(rolling)::value;
        if (familyAdhesion_) forceChunkFamilyOf<N, R, true>(i0, i1, maxRatio);
        else forceChunkFamilyOf<N, R, false>(i0, i1, maxRatio);
    };
    auto pickRolling = [&](auto normal) {
        using RC = FamilyRolling;
        switch (familyRolling_) {
        case RC::ConstantTorque: pick(normal, std::integral_constant<RC, RC::ConstantTorque>{}); break;
        case RC::ElasticPlastic: pick(normal, std::integral_constant<RC, RC::ElasticPlastic>{}); break;
        default: pick(normal, std::integral_constant<RC, RC::None>{}); break;
        }
    };
    using NC = FamilyNormal;
    switch (familyNormal_) {
    case NC::Hertz: pickRolling(std::integral_constant<NC, NC::Hertz>{}); break;
    case NC::Hysteretic: pickRolling(std::integral_constant<NC, NC::Hysteretic>{}); break;
    default: pickRolling(std::integral_constant<NC, NC::LinearSize>{}); break;
    }
}

// Per row i, its pair contacts then its wall contacts, each one detected, evaluated and applied to
// both partners at once, in the order forceChunk gives every particle its contributions (its
// block's rows before i as partner j, then its own row, then its walls; then the block below's,
// added after the pass); the laws' arithmetic except that a sphere pair's two spin terms and two
// torques each share one cross product (its contact point lies on the normal). So the forces equal
// the generic path's to rounding (tested) and do not depend on the thread count.
template <FamilyNormal Normal, FamilyRolling Rolling, bool Adhesion>
void DemSystem::forceChunkFamilyOf(std::uint32_t i0, std::uint32_t i1, double& maxRatio)
{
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
    const ContactFamilyCoefficients* co = familyCoeffs_.data();
    const double* reach = reachOfInteraction_.data();
    const std::size_t stride = static_cast<std::size_t>(stride_);
    const std::size_t nw = walls.size();
    const double h = dt;
    double mr = maxRatio;
    // Scratch of a group's reached pairs (slot, |d|^2, ri + rj, ri, rj, mi, mj,
    // interaction, then 1/|d|, overlap, R* and the stiffness terms) and where each
    // row's pairs start: a few kB that stay in L1.
    constexpr int kIn = 6, kOut = 7;
    static thread_local std::vector<std::uint32_t> reached, rowFirst;
    static thread_local std::vector<std::uint16_t> reachedInter;
    static thread_local std::vector<double> scratch;
    // Each interaction's spring constants for the vector pass (DemSystem::prepare).
    const double* sp = familySprings_.data();
    for (std::uint32_t g0 = i0; g0 < i1; g0 += kFusedGroupRows) {
        const std::uint32_t g1 = std::min<std::uint32_t>(i1, g0 + kFusedGroupRows);
        const std::size_t groupSlots = offset[g1] - offset[g0];
        if (reached.size() < groupSlots) {
            reached.resize(groupSlots);
            reachedInter.resize(groupSlots);
            scratch.resize((kIn + kOut) * groupSlots);
        }
        if (rowFirst.size() < kFusedGroupRows + 1) rowFirst.resize(kFusedGroupRows + 1);
        std::uint32_t* rch = reached.data();
        std::uint16_t* rit = reachedInter.data();
        std::uint32_t* first = rowFirst.data();
        const std::size_t cap = reached.size();
        double* sd2 = scratch.data();
        double* srsum = sd2 + cap;
        double* sri = srsum + cap;
        double* srj = sri + cap;
        double* smi = srj + cap;
        double* smj = smi + cap;
        double* sInv = smj + cap;
        double* sDelta = sInv + cap;
        double* sREff = sDelta + cap;
        double* sK = sREff + cap;
        double* sKt = sK + cap;
        double* sGt = sKt + cap;
        double* sDash = sGt + cap;
        // Pass 1, branch-free: which slots are within reach (contact or adhesive gap);
        // retire the contacts that ended. Every slot is written and the count advances
        // only for a reached one, so the writes are kept few.
        std::uint32_t nr = 0;
        for (std::uint32_t i = g0; i < g1; ++i) {
            first[i - g0] = nr;
            const Vec3 xi = x[i];
            const double ri = rad[i];
            for (std::uint32_t s = offset[i], s1 = offset[i + 1]; s < s1; ++s) {
                const std::uint32_t j = partner[s];
                const Vec3 d = x[j] - xi;
                const double rj = rad[j];
                const double rsum = rj + ri;
                const double lim = rsum + reach[inter[s]];
                const double d2 = d.squaredNorm();
                const bool in = d2 < lim * lim;
                rch[nr] = s;
                sd2[nr] = d2;
                srj[nr] = rj;
                nr += in;
                if (!in & (active[s] != 0)) {
                    active[s] = 0;
                    std::fill_n(hist + s * stride, stride, 0.0);
                }
            }
        }
        first[g1 - g0] = nr;
        // The reached pairs' own data: i's radius and mass, j's mass, the interaction; and
        // their spring histories fetched into the cache ahead of the row pass (a reached
        // slot's record is one or two lines of an array too large for the core's cache,
        // read at scattered places, so the hardware does not see it coming).
        for (std::uint32_t i = g0; i < g1; ++i) {
            const double ri = rad[i], mi = mass[i];
            for (std::uint32_t k = first[i - g0], ke = first[i - g0 + 1]; k < ke; ++k) {
                const std::uint32_t sl = rch[k];
                __builtin_prefetch(hist + sl * stride, 1);
                __builtin_prefetch(hist + sl * stride + stride - 1, 1);
                sri[k] = ri;
                smi[k] = mi;
                smj[k] = mass[partner[sl]];
                rit[k] = inter[sl];
                srsum[k] = srj[k] + ri;
            }
        }
        // The reached pairs' square roots and divisions for the whole group at once:
        // independent of each other, so they fill the vector lanes.
#pragma omp simd
        for (std::uint32_t k = 0; k < nr; ++k) {
            const double dist = std::sqrt(sd2[k]);
            const double ri = sri[k], rj = srj[k], mi = smi[k], mj = smj[k];
            const double rEff = ri * rj / (ri + rj);
            const double mEff = mi * mj / (mi + mj);
            const std::uint16_t it = rit[k];
            const double delta = srsum[k] - dist;
            sInv[k] = 1.0 / dist;
            sDelta[k] = delta;
            sREff[k] = rEff;
            if constexpr (Normal == FamilyNormal::Hertz) {
                // (an adhesive gap's terms are not used: 0, not the root of a negative)
                const double sqrtRd = std::sqrt(rEff * std::max(delta, 0.0));
                const double Sn = 2.0 * sp[5 * it + 0] * sqrtRd;
                const double gn = sp[5 * it + 2] * std::sqrt(Sn * mEff);
                sK[k] = (2.0 / 3.0) * Sn;
                sKt[k] = 8.0 * sp[5 * it + 1] * sqrtRd;
                sGt[k] = sp[5 * it + 3] * gn;
                sDash[k] = gn;
            } else {
                const double kn = sp[5 * it + 0] * rEff + sp[5 * it + 1];
                const double kt = sp[5 * it + 2] * kn;
                sK[k] = kn;
                sKt[k] = kt;
                sGt[k] = sp[5 * it + 3] * std::sqrt(mEff * kt);
                sDash[k] = sp[5 * it + 4] * std::sqrt(mEff * kn);
            }
        }
        // Pass 2, row by row: the reached pairs in slot order, then the walls.
        for (std::uint32_t i = g0; i < g1; ++i) {
            const Vec3 xi = x[i], vi = v[i], wi = w[i];
            const double ri = rad[i], mi = mass[i];
            Vec3 fi = f[i], ti = tq[i];
            for (std::uint32_t k = first[i - g0], ke = first[i - g0 + 1]; k < ke; ++k) {
                const std::uint32_t s = rch[k];
                const std::uint32_t j = partner[s];
                const Vec3 d = x[j] - xi;
                const double rj = srj[k], mj = smj[k];
                const Vec3 n = d * sInv[k];
                const double delta = sDelta[k];
                const double ai = ri - 0.5 * delta, aj = rj - 0.5 * delta;
                const Vec3 wj = w[j];
                const Vec3 vrel = vi - v[j] + (ai * wi + aj * wj).cross(n);
                const double vn = vrel.dot(n);
                const Vec3 vt = vrel - vn * n;
                const double rmin = std::min(ri, rj);
                if (delta > mr * rmin) mr = std::max(mr, delta / rmin);
                const PairStiffness st{sK[k], sKt[k], sGt[k], sDash[k]};
                Vec3 mroll;
                const Vec3 F = familyForce<Normal, Rolling, Adhesion>(co[rit[k]], st, delta, sREff[k], mi, mj, vn, vt,
                                                                   wi - wj, n, hist + s * stride, h, mroll);
                const Vec3 nxF = n.cross(F);
                fi += F;
                ti += ai * nxF + mroll;
                const bool own = j < i1; // else j is in the block above
                (own ? f : fAbove)[j] -= F;
                (own ? tq : tAbove)[j] += aj * nxF - mroll;
                active[s] = 1;
            }
            for (std::size_t k = 0; k < nw; ++k) {
                const std::size_t ws = static_cast<std::size_t>(i) * nw + k;
                if (!wNear[ws]) continue;
                Vec3 n;
                const double dist = wallDistance(k, xi, n);
                const double delta = ri - dist;
                const std::uint16_t it = wallInteraction_[k][mat[i]];
                double* hs = wHist + ws * stride;
                if (delta <= -reach[it]) {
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
                Vec3 mroll;
                PairStiffness st;
                if constexpr (Normal == FamilyNormal::Hertz) st = hertzStiffness(co[it].hertzC, mi, ri, std::max(delta, 0.0));
                else st = linearStiffness(co[it].linear, mi, ri);
                const Vec3 F = familyForce<Normal, Rolling, Adhesion>(co[it], st, delta, ri, mi, 0.0, vn, vt, wi, n, hs, h, mroll);
                fi += F;
                ti += ci.cross(F) + mroll;
                wActive[ws] = 1;
            }
            f[i] = fi;
            tq[i] = ti;
        }
    }
    maxRatio = mr;
}

} // namespace sinterbed::dem
