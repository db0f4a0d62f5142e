// DemSystem: set-up (particles, interaction tables), the time step and the
// bed diagnostics. Neighbour lists, forces and the fused Hertz kernel have
// their own files (system_neighbors.cpp, system_forces.cpp,
// system_fused_hertz.cpp).
#include "sinterbed/dem/system.hpp"
#include "system_constants.hpp"
#include "sinterbed/dem/shape/rigid_rotation.hpp"
#include "sinterbed/dem/shape/rounded_solid.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <type_traits>

namespace sinterbed::dem {
using detail::kNoInteraction;

DemSystem::DemSystem() : shape(std::make_unique<SphereShape>()) {}

std::uint32_t DemSystem::addParticle(std::uint16_t material, double radius, const Vec3& x, const Vec3& v)
{
    if (material >= materials.size()) throw DemError(fmt::format("particle material {} is not defined", material));
    if (!(radius > 0.0)) throw DemError(fmt::format("particle radius {} must be > 0", radius));
    const Material& m = materials[material];
    if (shape->oriented()) return addShapedParticle(material, radius, x, v);
    const double vol = shape->volume(radius);
    const double mass = m.density * vol;
    const std::uint32_t pid = nextId++;
    // surface split: a film of one thickness on the particle's surface
    const double liquid = m.liquidSplit == LiquidSplit::Surface ? m.liquidFilm * shape->surface(radius) : m.liquidFraction * vol;
    p.add(pid, material, radius, mass, shape->inertia(mass, radius), x, v, liquid);
    needRebuild_ = true;
    return pid;
}

std::uint32_t DemSystem::addShapedParticle(std::uint16_t material, double radius, const Vec3& x, const Vec3& v)
{
    // radius: the equal-volume one; the unit solid scaled to the diameter d = 2 radius
    const RoundedSolid* s = shape->solid(material);
    if (!s) throw DemError(fmt::format("material {} has no shape", material));
    const Material& m = materials[material];
    const double d = 2.0 * radius;
    const double mass = m.density * s->volume * d * d * d;
    const double liquid =
        m.liquidSplit == LiquidSplit::Surface ? m.liquidFilm * s->surface * d * d : m.liquidFraction * s->volume * d * d * d;
    if (!p.oriented() && p.size() > 0)
        throw DemError("a shaped particle cannot join spheres added before the shapes were set");
    const std::uint32_t pid = nextId++;
    // inertia 0 for the scalar kick: the rotation is the rigid-body pass's (principal moments)
    p.add(pid, material, d * s->boundingRadius, mass, 0.0, x, v, liquid);
    if (p.orientation.size() < p.size()) { // the first particle starts the arrays
        p.orientation.push_back(Eigen::Quaterniond::Identity());
        p.principalInertia.push_back(Vec3::Zero());
        p.scale.push_back(0.0);
    }
    p.principalInertia.back() = mass * d * d * s->principalInertiaPerMass;
    p.scale.back() = d;
    needRebuild_ = true;
    return pid;
}

void DemSystem::prepare()
{
    if (prepared_) return;
    const std::size_t nm = materials.size();
    if (interactions.size() == 0) throw DemError("no interactions defined");
    // Each pair slot: the laws' history, then the shape's (a direction, so antisymmetric).
    const int lawStride = interactions.historyStride();
    stride_ = std::max(1, lawStride + shape->pairHistorySize());
    reachOfInteraction_.resize(interactions.size());
    antisym_.assign(interactions.size(), std::vector<std::uint8_t>(stride_, 0));
    for (std::size_t k = 0; k < interactions.size(); ++k) {
        reachOfInteraction_[k] = interactions[k].reach();
        const auto& a = interactions[k].antisymmetric();
        for (std::size_t q = 0; q < a.size(); ++q) antisym_[k][q] = a[q] ? 1 : 0;
        for (int q = lawStride; q < lawStride + shape->pairHistorySize(); ++q) antisym_[k][q] = 1;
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
    // Fused loop of the contact family: one normal law and one rolling law for all.
    familyAll_ = !hertzHistoryAll_ && interactions.size() > 0;
    familyAdhesion_ = false;
    familyCoeffs_.clear();
    for (std::size_t k = 0; k < interactions.size(); ++k) {
        const Interaction& it = interactions[k];
        const InteractionSpec& sp = it.spec();
        ContactFamilyCoefficients c;
        if (it.isContactFamily()) {
            const std::string& normal = sp.normal.name;
            c.normal = normal == "hertz"               ? FamilyNormal::Hertz
                       : normal == "linear-hysteretic" ? FamilyNormal::Hysteretic
                                                       : FamilyNormal::LinearSize;
            if (c.normal == FamilyNormal::Hertz) c.hertzC = HertzHistoryCoefficients::of(sp.props);
            else if (c.normal == FamilyNormal::LinearSize)
                c.linear = LinearCoefficients::of(sp.props, sp.normal.params, true);
            else {
                c.linear = hystereticLoadingSpring(sp.props, sp.normal.params);
                c.stiffening = hystereticStiffening(sp.props.restitution, sp.normal.params.path());
            }
            c.mu = sp.props.friction;
            c.mur = sp.props.rollingFriction;
            c.rolling = sp.rolling.name == "constant-torque"   ? FamilyRolling::ConstantTorque
                        : sp.rolling.name == "elastic-plastic" ? FamilyRolling::ElasticPlastic
                                                               : FamilyRolling::None;
            if (c.rolling == FamilyRolling::ElasticPlastic)
                c.rollingDamping = elasticPlasticRollingDamping(sp.rolling.params);
            if (sp.adhesion.name == "force-fraction") {
                c.adhesion = ForceFractionAdhesion::of(sp.adhesion.params);
                familyAdhesion_ = true;
            }
        }
        if (k == 0) {
            familyNormal_ = c.normal;
            familyRolling_ = c.rolling;
        }
        // The loop's history record: [d_max (hysteretic)][tangential spring][rolling spring].
        const int normalHistory = c.normal == FamilyNormal::Hysteretic ? 1 : 0;
        familyAll_ = familyAll_ && it.isContactFamily() && it.tangentialOffset() == normalHistory &&
                     c.normal == familyNormal_ && c.rolling == familyRolling_ &&
                     (c.rolling != FamilyRolling::ElasticPlastic || it.rollingOffset() == normalHistory + 3);
        familyCoeffs_.push_back(c);
    }
    familySprings_.clear();
    for (const ContactFamilyCoefficients& c : familyCoeffs_) {
        if (c.normal == FamilyNormal::Hertz) {
            const HertzHistoryCoefficients& h = c.hertzC;
            familySprings_.insert(familySprings_.end(), {h.E, h.G, h.damp, h.shearRatio, 0.0});
        } else {
            const LinearCoefficients& l = c.linear;
            familySprings_.insert(familySprings_.end(), {l.fixedK > 0.0 ? 0.0 : l.sizeModulus,
                                                         l.fixedK > 0.0 ? l.fixedK : 0.0, l.ktRatio, l.tDamp,
                                                         2.0 * l.beta});
        }
    }
    if (shape->oriented()) {
        // the fused loops take every contact point on the line of centres: spheres only
        hertzHistoryAll_ = familyAll_ = false;
        for (const auto& w : walls)
            if (w->kind() != "plane" && w->kind() != "cylinder")
                throw DemError(fmt::format("a {} wall with shaped granules: only plane and cylinder walls (convex on "
                                           "the particles' side, so a body is nearest them at a corner) take shapes",
                                           w->kind()));
        if (embedding.enabled)
            throw DemError("embedded fines with shaped granules: embedding merges spheres only");
        for (const Material& m : materials)
            if (m.liquidFraction > 0.0 || m.liquidFilm > 0.0)
                throw DemError(fmt::format("material \"{}\" carries liquid with shaped granules: liquid bridges join "
                                           "spheres only", m.name));
    }
    // wall history: one record per particle and wall, or per core corner of a shaped granule
    wallStride_ = stride_;
    if (shape->oriented()) {
        std::size_t corners = 1;
        for (std::size_t m = 0; m < materials.size(); ++m)
            corners = std::max(corners, shape->solid(static_cast<std::uint16_t>(m))->core.vertices.size());
        wallStride_ = stride_ * static_cast<int>(corners);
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

std::string DemSystem::forceLoop()
{
    prepare();
    if (fusedKernel && hertzHistoryAll_) return "fused hertz-history";
    if (fusedKernel && familyAll_) {
        switch (familyNormal_) {
        case FamilyNormal::Hertz: return "fused hertz family";
        case FamilyNormal::Hysteretic: return "fused linear-hysteretic family";
        default: return "fused linear-size family";
        }
    }
    return "generic";
}

namespace {
// One half kick of a particle: the only form of it, so that the closing kick of a
// step gives the same bits whether it runs alone (kick) or in the next step's pass.
inline void halfKick(Vec3& v, Vec3& w, const Vec3& f, const Vec3& t, double invMass, double invInertia, double h)
{
    v += (h * invMass) * f;
    w += (h * invInertia) * t;
}

// The particle arrays the kicks and the drift touch, as unaliased pointers: through
// the store's vectors the compiler reloads every data pointer after each store.
struct MotionArrays {
    Vec3 *x, *v, *w;
    const Vec3 *f, *t, *xAtBuild;
    const double *invMass, *invInertia;
    explicit MotionArrays(ParticleStore& p)
        : x(p.x.data()), v(p.v.data()), w(p.w.data()), f(p.f.data()), t(p.t.data()), xAtBuild(p.xAtBuild.data()),
          invMass(p.invMass.data()), invInertia(p.invInertia.data())
    {
    }
};
} // namespace

void DemSystem::kickDrift(bool closingKickPending)
{
    const std::size_t n = p.size();
    const double h = 0.5 * dt, dtl = dt;
    double md2 = 0.0;
    constexpr double inf = std::numeric_limits<double>::infinity();
    double lx = inf, ly = inf, lz = inf, hx = -inf, hy = -inf, hz = -inf;
    const int team = n >= parallelMin ? omp_get_max_threads() : 1;
    const MotionArrays a(p);
#pragma omp parallel num_threads(team) reduction(max : md2, hx, hy, hz) reduction(min : lx, ly, lz) if (team > 1)
    {
        const auto [i0, i1] = ownedParticles(omp_get_thread_num(), omp_get_num_threads());
        Vec3* __restrict x = a.x;
        Vec3* __restrict v = a.v;
        Vec3* __restrict w = a.w;
        const Vec3* __restrict f = a.f;
        const Vec3* __restrict t = a.t;
        const Vec3* __restrict x0 = a.xAtBuild;
        const double* __restrict im = a.invMass;
        const double* __restrict ii = a.invInertia;
        auto pass = [&](auto closing) {
            for (std::size_t i = i0; i < i1; ++i) {
                Vec3 vi = v[i], wi = w[i];
                if constexpr (decltype(closing)::value) halfKick(vi, wi, f[i], t[i], im[i], ii[i], h); // the last step's
                halfKick(vi, wi, f[i], t[i], im[i], ii[i], h);
                v[i] = vi;
                w[i] = wi;
                const Vec3 xi = x[i] + dtl * vi;
                x[i] = xi;
                const Vec3 d = xi - x0[i];
                md2 = std::max(md2, d.squaredNorm());
                lx = std::min(lx, d.x()), ly = std::min(ly, d.y()), lz = std::min(lz, d.z());
                hx = std::max(hx, d.x()), hy = std::max(hy, d.y()), hz = std::max(hz, d.z());
            }
        };
        if (closingKickPending) pass(std::true_type{});
        else pass(std::false_type{});
    }
    if (p.oriented()) turnBodies(closingKickPending, true, true);
    maxDisp2_ = md2;
    dispSpread2_ = n == 0 ? 0.0 : (hx - lx) * (hx - lx) + (hy - ly) * (hy - ly) + (hz - lz) * (hz - lz);
}

void DemSystem::turnBodies(bool closingKick, bool openingKick, bool drift)
{
    // Per body: its momentum in the principal frame, the half kicks of the torque, the
    // splitting's free flight (rigid_rotation.hpp), then the world angular velocity again.
    const std::size_t n = p.size();
    const double h = 0.5 * dt;
    const int team = n >= parallelMin ? omp_get_max_threads() : 1;
#pragma omp parallel for num_threads(team) schedule(static) if (team > 1)
    for (std::size_t i = 0; i < n; ++i) {
        RigidRotation r;
        r.orientation = p.orientation[i];
        r.inertia = p.principalInertia[i];
        r.momentum = r.inertia.cwiseProduct(r.orientation.conjugate() * p.w[i]);
        if (closingKick) r.kick(p.t[i], h);
        if (openingKick) r.kick(p.t[i], h);
        if (drift) r.drift(dt);
        p.orientation[i] = r.orientation;
        p.w[i] = r.angularVelocity();
    }
}

void DemSystem::kick()
{
    const std::size_t n = p.size();
    const double h = 0.5 * dt;
    const int team = n >= parallelMin ? omp_get_max_threads() : 1;
    const MotionArrays a(p);
#pragma omp parallel num_threads(team) if (team > 1)
    {
        const auto [i0, i1] = ownedParticles(omp_get_thread_num(), omp_get_num_threads());
        Vec3* __restrict v = a.v;
        Vec3* __restrict w = a.w;
        const Vec3* __restrict f = a.f;
        const Vec3* __restrict t = a.t;
        const double* __restrict im = a.invMass;
        const double* __restrict ii = a.invInertia;
        for (std::size_t i = i0; i < i1; ++i) halfKick(v[i], w[i], f[i], t[i], im[i], ii[i], h);
    }
    if (p.oriented()) turnBodies(true, false, false);
}

void DemSystem::step()
{
    advance(false, false);
}

void DemSystem::run(std::uint64_t steps)
{
    // Within one call nothing reads the particles between two steps, so each step's
    // closing half kick joins the next step's kick-drift pass (one sweep of the particle
    // arrays instead of two: dem/README.md, "Deferred closing kick"). The last step of
    // the call kicks at once, so the state between calls is that of step().
    bool pending = false;
    for (std::uint64_t k = 0; k < steps; ++k) pending = advance(pending, k + 1 < steps);
}

bool DemSystem::advance(bool closingKickPending, bool mayDeferKick)
{
    using clock = std::chrono::steady_clock;
    auto secs = [](clock::time_point a, clock::time_point b) { return std::chrono::duration<double>(b - a).count(); };
    if (!forcesValid_) computeForces();
    const auto t0 = clock::now();
    kickDrift(closingKickPending);
    const auto t1 = clock::now();
    if (needRebuild_ || dispSpread2_ > skin * skin || maxDisp2_ > skin * skin) rebuildNeighbors();
    const auto t2 = clock::now();
    computeForces();
    const auto t3 = clock::now();
    if (embedding.enabled && (stepCount + 1) % static_cast<std::uint64_t>(std::max(1, embedding.interval)) == 0)
        embedEngulfedFines();
    const auto t3e = clock::now();
    // The blow-up check reads the velocities, so a step that ends with one kicks now.
    const bool checks = checkInterval > 0 && (stepCount + 1) % checkInterval == 0;
    const bool defer = mayDeferKick && !checks && forcesValid_;
    if (!defer) kick();
    const auto t4 = clock::now();
    time += dt;
    ++stepCount;
    particleSteps += p.size();
    if (checks) checkBlowUp();
    const auto t5 = clock::now();
    phaseTimes.integrate += secs(t0, t1) + secs(t3e, t4);
    phaseTimes.rebuild += secs(t1, t2);
    phaseTimes.forces += secs(t2, t3);
    phaseTimes.checks += secs(t4, t5) + secs(t3, t3e);
    return defer;
}

double DemSystem::kineticEnergy() const
{
    // Serial sum in particle order: reproducible.
    double e = 0.0;
    for (std::size_t i = 0; i < p.size(); ++i) {
        e += 0.5 * p.mass[i] * p.v[i].squaredNorm();
        if (p.oriented()) {
            const Vec3 wb = p.orientation[i].conjugate() * p.w[i];
            e += 0.5 * wb.dot(p.principalInertia[i].cwiseProduct(wb));
        } else if (p.invInertia[i] > 0) {
            e += 0.5 / p.invInertia[i] * p.w[i].squaredNorm();
        }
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
            const double d = shape->pairOverlap(p, i, j);
            if (d > 0) {
                ++s.pairContacts;
                sum += d;
                s.maxOverlap = std::max(s.maxOverlap, d);
            }
        }
    for (std::size_t i = 0; i < p.size(); ++i)
        for (const auto& w : walls)
            if (shape->wallOverlap(p, i, *w) > 0) ++s.wallContacts;
    s.meanOverlap = s.pairContacts ? sum / s.pairContacts : 0.0;
    s.coordination = s.particles ? 2.0 * s.pairContacts / s.particles : 0.0;
    return s;
}

std::size_t DemSystem::memoryBytes() const
{
    std::size_t b = nl.memoryBytes() + wallHistory.capacity() * 8 + wallActive.capacity();
    // the rebuild's workspace, kept between rebuilds
    b += spareList_.memoryBytes() + grid_.memoryBytes() + (order_.capacity() + rowFill_.capacity()) * 4;
    for (const auto& f : found_) b += f.capacity() * sizeof(f[0]);
    b += permuteScratch_.memoryBytes() + wallMovedTo_.capacity() * sizeof(std::size_t) +
         wallMovedHistory_.capacity() * 8 + wallMovedActive_.capacity();
    b += p.id.capacity() * 4 + p.material.capacity() * 2;
    b += (p.radius.capacity() + p.mass.capacity() + p.invMass.capacity() + p.invInertia.capacity() +
          p.liquid.capacity()) * 8;
    b += (p.x.capacity() + p.v.capacity() + p.w.capacity() + p.f.capacity() + p.t.capacity() +
          p.xAtBuild.capacity() + p.fExt.capacity()) * sizeof(Vec3);
    return b;
}

void DemSystem::checkBlowUp() const
{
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
            "blow-up at t = {:.6g} s (step {}): an overlap reached {:.1f} % of the smaller {} (limit {:.1f} %). "
            "Likely cause: the time step {:.3g} s is too large, or the Young's modulus is too low for the impact "
            "speed{}, or particles were inserted overlapping",
            time, stepCount, 100 * lastMaxOverlapRatio_, p.oriented() ? "rounding radius" : "radius",
            100 * limits.maxOverlapRatio, dt, p.oriented() ? " (or the shapes' rounding too small for it)" : ""));
    const double vmax = maxSpeed();
    if (vmax > limits.maxSpeed)
        throw BlowUpError(fmt::format(
            "blow-up at t = {:.6g} s (step {}): a particle reached {:.3g} m/s (limit {:.3g} m/s), i.e. kinetic "
            "energy was created. Likely cause: the time step {:.3g} s is too large for the contact stiffness",
            time, stepCount, vmax, limits.maxSpeed, dt));
}

} // namespace sinterbed::dem
