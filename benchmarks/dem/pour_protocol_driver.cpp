// Quick timing driver: the LIGGGHTS peer pour (shared/peers/liggghts) built
// directly in C++, without a recipe. Usage: pour_protocol_driver [d_mm] [N] [threads] [xyzr-out]
#include "sinterbed/dem/pour/pour_settle.hpp"
#include "sinterbed/dem/time_step.hpp"

#include <fmt/core.h>
#include <omp.h>

#include <chrono>
#include <cmath>
#include <cstdlib>

using namespace sinterbed::dem;

int main(int argc, char** argv)
{
    const double d = (argc > 1 ? std::atof(argv[1]) : 3.0) * 1e-3;
    const double D = 0.070, H = 0.200, E = 1e7, nu = 0.25, rho = 2500, e = 0.77, mu = 0.39;
    const double Vp = M_PI / 6 * d * d * d;
    const std::uint64_t N = argc > 2 ? std::atoll(argv[2]) : std::llround(0.6 * M_PI * 0.25 * D * D * 0.150 / Vp);
    if (argc > 3) omp_set_num_threads(std::atoi(argv[3]));
    DemSystem sys;
    // SINTERBED_DEM_FUSED=0: the generic batched law path instead of the (default) fused hertz + history loop.
    if (const char* g = std::getenv("SINTERBED_DEM_FUSED")) sys.fusedKernel = std::atoi(g) != 0;
    sys.materials.push_back(Material{"glass", rho, E, nu, 0});
    sys.interactions.resize(1);
    InteractionSpec spec;
    spec.props.youngsEff = effectiveYoungs(sys.materials[0], sys.materials[0]);
    spec.props.shearEff = effectiveShear(sys.materials[0], sys.materials[0]);
    spec.props.restitution = e;
    spec.props.friction = mu;
    spec.kind = PairKind::ParticleParticle;
    sys.interactions.set(0, 0, spec);
    spec.kind = PairKind::ParticleWall;
    sys.interactions.set(0, 0, spec);
    sys.walls.push_back(std::make_unique<PlaneWall>(0, Vec3::Zero(), Vec3::UnitZ()));
    sys.walls.push_back(std::make_unique<CylinderWall>(0, 0, 0, D / 2));
    sys.domainLo = Vec3(-D / 2 - d, -D / 2 - d, -d);
    sys.domainHi = Vec3(D / 2 + d, D / 2 + d, H + d);
    // SINTERBED_DEM_SKIN: the Verlet skin as a fraction of d (default 0.25, the peer's `neighbor 0.25*d`).
    const char* skinEnv = std::getenv("SINTERBED_DEM_SKIN");
    sys.skin = (skinEnv ? std::atof(skinEnv) : 0.25) * d;
    sys.dt = 0.15 * rayleighTime(d / 2, sys.materials[0]);
    PourSpec pour;
    pour.zoneRadius = D / 2 - 0.6 * d;
    pour.zoneBottom = H - 0.040;
    pour.zoneTop = H - 0.6 * d;
    const double Vins = M_PI * pour.zoneRadius * pour.zoneRadius * (pour.zoneTop - pour.zoneBottom);
    const double nbatch = std::floor(0.15 * Vins / Vp);
    const double steps = std::llround(0.035 / sys.dt);
    pour.massRate = (nbatch + 0.5) * rho * Vp / (steps * sys.dt);
    pour.batchInterval = 0.035;
    pour.targetCount = N;
    SettleSpec settle;
    settle.minTime = settle.maxTime = 0.5;
    PourSettle ps(sys, pour, settle, std::make_shared<MonodisperseSampler>(d), 32452843);
    const auto t0 = std::chrono::steady_clock::now();
    ps.run();
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    const ContactStats cs = sys.contactStats();
    fmt::print("N={} steps={} dt={:.5g} batches={} wall={:.2f}s particle-steps={:.4g} rate={:.4g} p-steps/s "
               "rebuilds={} coordination={:.3f} maxOverlap/d={:.4f} KE/N={:.3g} threads={}\n",
               sys.p.size(), sys.stepCount, sys.dt, ps.state().batches, wall, double(sys.particleSteps),
               sys.particleSteps / wall, sys.rebuilds, cs.coordination, cs.maxOverlap / d,
               sys.kineticEnergy() / sys.p.size(), omp_get_max_threads());
    fmt::print("phases: forces {:.2f} s, rebuild {:.2f} s, integrate {:.2f} s, checks {:.2f} s, rest (pour) {:.2f} s\n",
               sys.phaseTimes.forces, sys.phaseTimes.rebuild, sys.phaseTimes.integrate, sys.phaseTimes.checks,
               wall - sys.phaseTimes.forces - sys.phaseTimes.rebuild - sys.phaseTimes.integrate - sys.phaseTimes.checks);
    if (argc > 4) {
        FILE* f = std::fopen(argv[4], "w");
        for (std::size_t i = 0; i < sys.p.size(); ++i)
            std::fprintf(f, "%.9e %.9e %.9e %.9e\n", sys.p.x[i].x(), sys.p.x[i].y(), sys.p.x[i].z(), sys.p.radius[i]);
        std::fclose(f);
    }
    return 0;
}
