#include "sinterbed/dem/system.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>

namespace sinterbed::dem {
namespace {
constexpr std::uint32_t kChunk = 32; // particles per force-pass work item
constexpr std::uint16_t kNoInteraction = 0xFFFF;
} // namespace

DemSystem::DemSystem() : shape(std::make_unique<SphereShape>()) {}

std::uint32_t DemSystem::addParticle(std::uint16_t material, double radius, const Vec3& x, const Vec3& v)
{
    if (material >= materials.size()) throw DemError(fmt::format("particle material {} is not defined", material));
    if (!(radius > 0.0)) throw DemError(fmt::format("particle radius {} must be > 0", radius));
    const Material& m = materials[material];
    const double vol = shape->volume(radius);
    const double mass = m.density * vol;
    const std::uint32_t pid = nextId++;
    p.add(pid, material, radius, mass, shape->inertia(mass, radius), x, v, m.liquidFraction * vol);
    needRebuild_ = true;
    return pid;
}

void DemSystem::prepare()
{
    if (prepared_) return;
    const std::size_t nm = materials.size();
    if (interactions.size() == 0) throw DemError("no interactions defined");
    stride_ = std::max(1, interactions.historyStride());
    reachOfInteraction_.resize(interactions.size());
    antisym_.assign(interactions.size(), std::vector<std::uint8_t>(stride_, 0));
    for (std::size_t k = 0; k < interactions.size(); ++k) {
        reachOfInteraction_[k] = interactions[k].reach();
        const auto& a = interactions[k].antisymmetric();
        for (std::size_t q = 0; q < a.size(); ++q) antisym_[k][q] = a[q] ? 1 : 0;
    }
    ppInteraction_.assign(nm * nm, kNoInteraction);
    for (std::size_t a = 0; a < nm; ++a)
        for (std::size_t b = 0; b < nm; ++b)
            if (interactions.has(a, b, PairKind::ParticleParticle))
                ppInteraction_[a * nm + b] = interactions.index(a, b, PairKind::ParticleParticle);
    wallInteraction_.assign(walls.size(), std::vector<std::uint16_t>(nm, kNoInteraction));
    for (std::size_t w = 0; w < walls.size(); ++w)
        for (std::size_t a = 0; a < nm; ++a)
            if (interactions.has(a, walls[w]->material(), PairKind::ParticleWall))
                wallInteraction_[w][a] = interactions.index(a, walls[w]->material(), PairKind::ParticleWall);
    extra_ = interactions.maxReach() + skin;
    nl.stride = stride_;
    // Fused kernel: every interaction hertz + history (no rolling, no adhesion).
    hertzHistoryAll_ = true;
    hhCoeffs_.clear();
    for (std::size_t k = 0; k < interactions.size(); ++k) {
        const Interaction& it = interactions[k];
        hertzHistoryAll_ = hertzHistoryAll_ && it.isHertzHistory() && it.tangentialOffset() == 0 &&
                           it.reach() == 0.0;
        hhCoeffs_.push_back(HertzHistoryCoefficients::of(it.spec().props));
    }
    wallGeom_.assign(walls.size(), WallGeom{});
    for (std::size_t w = 0; w < walls.size(); ++w) {
        WallGeom& g = wallGeom_[w];
        if (const auto* pl = dynamic_cast<const PlaneWall*>(walls[w].get())) {
            g.kind = 0;
            g.point = pl->point();
            g.inward = pl->inward();
            g.towards = -pl->inward();
        } else if (const auto* cy = dynamic_cast<const CylinderWall*>(walls[w].get())) {
            g.kind = 1;
            g.cx = cy->cx();
            g.cy = cy->cy();
            g.radius = cy->radius();
        }
    }
    prepared_ = true;
}

void DemSystem::permuteWallContacts(const std::vector<std::uint32_t>& order)
{
    const std::size_t nw = walls.size(), blk = nw * static_cast<std::size_t>(stride_);
    std::vector<double> wh(order.size() * blk);
    std::vector<std::uint8_t> wa(order.size() * nw);
    for (std::size_t k = 0; k < order.size(); ++k) {
        std::copy_n(&wallHistory[order[k] * blk], blk, &wh[k * blk]);
        std::copy_n(&wallActive[order[k] * nw], nw, &wa[k * nw]);
    }
    wallHistory.swap(wh);
    wallActive.swap(wa);
}

void DemSystem::rebuildNeighbors()
{
    prepare();
    const std::size_t n = p.size();
    const std::size_t nw = walls.size();
    // Every particle material present must have its interactions defined.
    for (std::size_t i = listRows_; i < n; ++i)
        for (std::size_t w = 0; w < nw; ++w)
            if (wallInteraction_[w][p.material[i]] == kNoInteraction)
                throw DemError(fmt::format("no particle-wall interaction between material \"{}\" and wall {} "
                                           "(material \"{}\")",
                                           materials[p.material[i]].name, w, materials[walls[w]->material()].name));
    wallHistory.resize(n * nw * stride_, 0.0);
    wallActive.resize(n * nw, 0);

    grid_.build(p, domainLo, domainHi, extra_);
    const std::vector<std::uint32_t> order = grid_.spatialOrder(); // new k <- old order[k]
    p.permute(order);
    permuteWallContacts(order);
    grid_.build(p, domainLo, domainHi, extra_); // bins in the new order

    NeighborList old = std::move(nl);
    const std::size_t oldRows = listRows_;
    nl = NeighborList{};
    nl.stride = stride_;
    nl.blockStart = grid_.layerStarts();

    // Candidate search in contiguous index ranges per thread; each pair is
    // stored in the row of its lower index. Rows are filled in the order the
    // pairs were generated (by generating particle), which does not depend on
    // the number of ranges, hence not on the thread count.
    const int nt = omp_get_max_threads();
    std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> found(nt);
    std::vector<std::size_t> rangeBegin(nt + 1);
    for (int t = 0; t <= nt; ++t) rangeBegin[t] = n * t / nt;
    const double extra = extra_;
#pragma omp parallel for num_threads(nt) if (n >= parallelMin)
    for (int t = 0; t < nt; ++t) {
        auto& out = found[t];
        for (std::size_t i = rangeBegin[t]; i < rangeBegin[t + 1]; ++i) {
            const Vec3 xi = p.x[i];
            const double ri = p.radius[i] + extra;
            const std::uint32_t ii = static_cast<std::uint32_t>(i);
            grid_.forEachCandidate(ii, xi, [&](std::uint32_t j) {
                const double cut = ri + p.radius[j];
                if ((p.x[j] - xi).squaredNorm() < cut * cut) out.emplace_back(std::min(ii, j), std::max(ii, j));
            });
        }
    }
    nl.offset.assign(n + 1, 0);
    std::size_t ns = 0;
    for (const auto& f : found) {
        ns += f.size();
        for (const auto& pr : f) ++nl.offset[pr.first + 1];
    }
    if (ns > 0xFFFFFFF0ull) throw DemError("neighbour list exceeds 2^32 slots");
    for (std::size_t i = 0; i < n; ++i) nl.offset[i + 1] += nl.offset[i];
    nl.partner.resize(ns);
    {
        std::vector<std::uint32_t> fill(nl.offset.begin(), nl.offset.end() - 1);
        for (const auto& f : found)
            for (const auto& pr : f) nl.partner[fill[pr.first]++] = pr.second;
    }
    nl.inter.resize(ns);
    nl.history.assign(ns * stride_, 0.0);
    nl.active.assign(ns, 0);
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
    for (std::size_t i = 0; i < n; ++i) p.xAtBuild[i] = p.x[i];
    // Walls a particle can reach before the next rebuild (it moves < skin/2).
    wallNear_.assign(n * nw, 0);
    const double wallReach = interactions.maxReach() + skin;
    for (std::size_t i = 0; i < n; ++i)
        for (std::size_t w = 0; w < nw; ++w) {
            Vec3 dir;
            wallNear_[i * nw + w] = walls[w]->distance(p.x[i], dir) - p.radius[i] < wallReach;
        }
    listRows_ = n;
    needRebuild_ = false;
    maxDisp2_ = 0;
    ++rebuilds;
}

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
#pragma omp parallel for schedule(static) if (par)
    for (std::size_t i = 0; i < n; ++i) {
        p.f[i] = p.mass[i] * g;
        p.t[i].setZero();
    }
    if (p.fExt.size() == n) {
#pragma omp parallel for schedule(static) if (par)
        for (std::size_t i = 0; i < n; ++i) p.f[i] += p.fExt[i];
    }
    const std::size_t nBlocks = nl.blockStart.empty() ? 0 : nl.blockStart.size() - 1;
    const bool fused = fusedKernel && hertzHistoryAll_;

#pragma omp parallel num_threads(nt) reduction(max : maxRatio) if (par)
    {
        const int tid = omp_get_thread_num();
        ContactBatch& b = batches_[tid];
        events_[tid].clear();
        b.events = &events_[tid];
        b.liquid = p.liquid.data();
        b.maxOverlapRatio = 0.0;
        // Even blocks, then odd blocks: a block writes only to itself and the
        // next one, so blocks of one parity never touch the same particle.
        for (std::size_t parity = 0; parity < 2; ++parity) {
#pragma omp for schedule(dynamic, 1)
            for (std::size_t blk = parity; blk < nBlocks; blk += 2) {
                if (fused)
                    forceChunkHertzHistory(nl.blockStart[blk], nl.blockStart[blk + 1], b.maxOverlapRatio);
                else
                    for (std::uint32_t c0 = nl.blockStart[blk]; c0 < nl.blockStart[blk + 1]; c0 += kChunk)
                        forceChunk(c0, std::min<std::uint32_t>(nl.blockStart[blk + 1], c0 + kChunk), b, ctx);
            }
        }
        maxRatio = std::max(maxRatio, b.maxOverlapRatio);
    }
    lastMaxOverlapRatio_ = maxRatio;
    processBridgeEvents();
    forcesValid_ = true;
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

inline double DemSystem::wallDistance(std::size_t w, const Vec3& x, Vec3& n) const
{
    // The same arithmetic as PlaneWall::distance and CylinderWall::distance.
    const WallGeom& g = wallGeom_[w];
    if (g.kind == 0) {
        n = g.towards;
        return (x - g.point).dot(g.inward);
    }
    if (g.kind == 1) {
        const double dx = x.x() - g.cx, dy = x.y() - g.cy;
        const double rho = std::sqrt(dx * dx + dy * dy);
        const double inv = 1.0 / rho;
        if (rho > 0.0) n = Vec3(dx * inv, dy * inv, 0.0);
        else n = Vec3(1.0, 0.0, 0.0);
        return g.radius - rho;
    }
    return walls[w]->distance(x, n);
}

// Fused force loop for hertz + history: per row i, its pair contacts then its
// wall contacts, each one detected, evaluated and applied to both partners at
// once. Every particle receives the same contributions in the same order as
// in forceChunk (rows before i as partner j, then its own row, then its
// walls), and every contact's arithmetic is that of the laws, so the result
// is bit-identical to the generic path. i's force and torque stay in
// registers during its row (no later row of the block touches them).
void DemSystem::forceChunkHertzHistory(std::uint32_t i0, std::uint32_t i1, double& maxRatio)
{
    const Vec3* x = p.x.data();
    const Vec3* v = p.v.data();
    const Vec3* w = p.w.data();
    Vec3* f = p.f.data();
    Vec3* tq = p.t.data();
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
    static thread_local std::vector<std::uint32_t> touching;
    for (std::uint32_t i = i0; i < i1; ++i) {
        const Vec3 xi = x[i], vi = v[i], wi = w[i];
        const double ri = rad[i], mi = mass[i];
        Vec3 fi = f[i], ti = tq[i];
        // Pass 1, branch-free: which slots of the row touch (the test is
        // unpredictable, so it selects instead of branching); retire the
        // contacts that ended (rare, hence a predictable branch).
        const std::uint32_t s0 = offset[i], s1 = offset[i + 1];
        if (touching.size() < s1 - s0) touching.resize(s1 - s0);
        std::uint32_t* tch = touching.data();
        std::uint32_t nt = 0;
        for (std::uint32_t s = s0; s < s1; ++s) {
            const std::uint32_t j = partner[s];
            const Vec3 d = x[j] - xi;
            const double rsum = rad[j] + ri; // reach is 0 for these laws
            const bool touch = d.squaredNorm() < rsum * rsum;
            tch[nt] = s;
            nt += touch;
            if (!touch & (active[s] != 0)) {
                active[s] = 0;
                std::fill_n(hist + s * stride, stride, 0.0);
            }
        }
        // Pass 2: the touching pairs, in slot order.
        for (std::uint32_t k = 0; k < nt; ++k) {
            const std::uint32_t s = tch[k];
            const std::uint32_t j = partner[s];
            const Vec3 d = x[j] - xi;
            const double dist2 = d.squaredNorm();
            const double rj = rad[j];
            const double rsum = rj + ri;
            const double dist = std::sqrt(dist2);
            const Vec3 n = d * (1.0 / dist);
            const double delta = rsum - dist;
            const Vec3 ci = (ri - 0.5 * delta) * n;
            const Vec3 cj = -(rj - 0.5 * delta) * n;
            const double mj = mass[j];
            const double rEff = ri * rj / (ri + rj);
            const double mEff = mi * mj / (mi + mj);
            Vec3 vrel = vi + wi.cross(ci);
            vrel -= v[j] + w[j].cross(cj);
            const double vn = vrel.dot(n);
            const Vec3 vt = vrel - vn * n;
            // overlap ratio for the blow-up check; the division only when it may be a new maximum
            const double rmin = std::min(ri, rj);
            if (delta > mr * rmin) mr = std::max(mr, delta / rmin);
            const Vec3 F = hertzHistoryForce(co[inter[s]], delta, rEff, mEff, vn, vt, n, hist + s * stride, h);
            fi += F;
            ti += ci.cross(F) + zero;
            f[j] -= F;
            tq[j] -= cj.cross(F) + zero;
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
    maxRatio = mr;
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

void DemSystem::kickDrift()
{
    const std::size_t n = p.size();
    const double h = 0.5 * dt, dtl = dt;
    double md2 = 0.0;
#pragma omp parallel for schedule(static) reduction(max : md2) if (n >= parallelMin)
    for (std::size_t i = 0; i < n; ++i) {
        p.v[i] += (h * p.invMass[i]) * p.f[i];
        p.w[i] += (h * p.invInertia[i]) * p.t[i];
        p.x[i] += dtl * p.v[i];
        md2 = std::max(md2, (p.x[i] - p.xAtBuild[i]).squaredNorm());
    }
    maxDisp2_ = md2;
}

void DemSystem::kick()
{
    const std::size_t n = p.size();
    const double h = 0.5 * dt;
#pragma omp parallel for schedule(static) if (n >= parallelMin)
    for (std::size_t i = 0; i < n; ++i) {
        p.v[i] += (h * p.invMass[i]) * p.f[i];
        p.w[i] += (h * p.invInertia[i]) * p.t[i];
    }
}

void DemSystem::step()
{
    using clock = std::chrono::steady_clock;
    auto secs = [](clock::time_point a, clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
    if (!forcesValid_) computeForces();
    const auto t0 = clock::now();
    kickDrift();
    const auto t1 = clock::now();
    if (needRebuild_ || maxDisp2_ > 0.25 * skin * skin) rebuildNeighbors();
    const auto t2 = clock::now();
    computeForces();
    const auto t3 = clock::now();
    if (embedding.enabled && (stepCount + 1) % static_cast<std::uint64_t>(std::max(1, embedding.interval)) == 0)
        embedEngulfedFines();
    const auto t3e = clock::now();
    kick();
    const auto t4 = clock::now();
    time += dt;
    ++stepCount;
    particleSteps += p.size();
    if (checkInterval > 0 && stepCount % checkInterval == 0) checkBlowUp();
    const auto t5 = clock::now();
    phaseTimes.integrate += secs(t0, t1) + secs(t3e, t4);
    phaseTimes.rebuild += secs(t1, t2);
    phaseTimes.forces += secs(t2, t3);
    phaseTimes.checks += secs(t4, t5) + secs(t3, t3e);
}

void DemSystem::run(std::uint64_t steps)
{
    for (std::uint64_t k = 0; k < steps; ++k) step();
}

double DemSystem::kineticEnergy() const
{
    // Serial sum in particle order: reproducible.
    double e = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        e += 0.5 * p.mass[i] * p.v[i].squaredNorm();
        if (p.invInertia[i] > 0) e += 0.5 / p.invInertia[i] * p.w[i].squaredNorm();
    }
    return e;
}

double DemSystem::maxSpeed() const
{
    double m = 0.0;
    for (const Vec3& v : p.v) m = std::max(m, v.squaredNorm());
    return std::sqrt(m);
}

ContactStats DemSystem::contactStats() const
{
    ContactStats s;
    s.particles = p.size();
    double sum = 0;
    for (std::size_t i = 0; i < nl.rows() && i < p.size(); ++i)
        for (std::uint32_t q = nl.offset[i]; q < nl.offset[i + 1]; ++q) {
            const std::uint32_t j = nl.partner[q];
            const double d = p.radius[i] + p.radius[j] - (p.x[j] - p.x[i]).norm();
            if (d > 0) {
                ++s.pairContacts;
                sum += d;
                s.maxOverlap = std::max(s.maxOverlap, d);
            }
        }
    for (std::size_t i = 0; i < p.size(); ++i)
        for (const auto& w : walls) {
            Vec3 n;
            if (w->distance(p.x[i], n) < p.radius[i]) ++s.wallContacts;
        }
    s.meanOverlap = s.pairContacts ? sum / s.pairContacts : 0.0;
    s.coordination = s.particles ? 2.0 * s.pairContacts / s.particles : 0.0;
    return s;
}

std::size_t DemSystem::memoryBytes() const
{
    std::size_t b = nl.memoryBytes() + wallHistory.capacity() * 8 + wallActive.capacity();
    b += p.id.capacity() * 4 + p.material.capacity() * 2;
    b += (p.radius.capacity() + p.mass.capacity() + p.invMass.capacity() + p.invInertia.capacity() +
          p.liquid.capacity()) * 8;
    b += (p.x.capacity() + p.v.capacity() + p.w.capacity() + p.f.capacity() + p.t.capacity() +
          p.xAtBuild.capacity() + p.fExt.capacity()) * sizeof(Vec3);
    return b;
}

void DemSystem::checkBlowUp() const
{
    const double tRay = 0; (void)tRay;
    for (std::size_t i = 0; i < p.size(); ++i) {
        const Vec3& x = p.x[i];
        if (!x.allFinite() || !p.v[i].allFinite())
            throw BlowUpError(fmt::format(
                "blow-up at t = {:.6g} s (step {}): particle {} has a non-finite position or velocity. Likely cause: "
                "the time step {:.3g} s is too large for the contact stiffness; lower time_step.safety_rayleigh "
                "or time_step.fixed",
                time, stepCount, p.id[i], dt));
        const double r = p.radius[i];
        if ((x.array() < domainLo.array() - r).any() || (x.array() > domainHi.array() + r).any())
            throw BlowUpError(fmt::format(
                "blow-up at t = {:.6g} s (step {}): particle {} left the domain at ({:.4g}, {:.4g}, {:.4g}) m "
                "(domain {:.4g}..{:.4g}, {:.4g}..{:.4g}, {:.4g}..{:.4g}). Likely cause: it passed through a wall "
                "because the time step is too large or the wall too soft, or it was inserted overlapping a wall",
                time, stepCount, p.id[i], x.x(), x.y(), x.z(), domainLo.x(), domainHi.x(), domainLo.y(),
                domainHi.y(), domainLo.z(), domainHi.z()));
    }
    if (lastMaxOverlapRatio_ > limits.maxOverlapRatio)
        throw BlowUpError(fmt::format(
            "blow-up at t = {:.6g} s (step {}): an overlap reached {:.1f} % of the smaller radius (limit {:.1f} %). "
            "Likely cause: the time step {:.3g} s is too large, or the Young's modulus is too low for the impact "
            "speed, or particles were inserted overlapping",
            time, stepCount, 100 * lastMaxOverlapRatio_, 100 * limits.maxOverlapRatio, dt));
    const double vmax = maxSpeed();
    if (vmax > limits.maxSpeed)
        throw BlowUpError(fmt::format(
            "blow-up at t = {:.6g} s (step {}): a particle reached {:.3g} m/s (limit {:.3g} m/s), i.e. kinetic "
            "energy was created. Likely cause: the time step {:.3g} s is too large for the contact stiffness",
            time, stepCount, vmax, limits.maxSpeed, dt));
}

} // namespace sinterbed::dem
