// DemSystem's time step: the half kicks, the drift and the rigid-body rotation
// of shaped granules around the neighbour-list rebuild and the force pass.
#include "sinterbed/dem/system.hpp"
#include "sinterbed/dem/shape/rigid_rotation.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <limits>
#include <type_traits>

namespace sinterbed::dem {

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

} // namespace sinterbed::dem
