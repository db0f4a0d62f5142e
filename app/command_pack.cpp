// `sinterbed pack RECIPE.toml [-o OUTDIR] [--threads N] [--restart CHECKPOINT | --resume]`:
// pour and settle a bed with the DEM engine, write bed.h5, bed.vtp (and
// wall_K.stl for each STL wall, in metres), a
// checkpoint and a report. Ctrl-C or SIGTERM (a job scheduler's kill, a
// closed session) writes a checkpoint and exits cleanly; --resume continues
// from OUTDIR's checkpoint when it was written from the same recipe, and
// refuses a damaged one or one of another recipe unless --fresh is given.
#include "lammps_pack.hpp"
#include "output_lock.hpp"
#include "pack_summary.hpp"
#include "sinterbed/dem/bed_analysis.hpp"
#include "sinterbed/dem/io/bed_file.hpp"
#include "sinterbed/dem/io/pour_snapshots.hpp"
#include "sinterbed/dem/io/vtp_writer.hpp"
#include "sinterbed/dem/moving_particles.hpp"
#include "sinterbed/dem/pour/pour_settle.hpp"
#include "sinterbed/dem/pour/progress_estimate.hpp"
#include "sinterbed/dem/recipe.hpp"

#include <CLI/CLI.hpp>
#include <fmt/core.h>
#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <memory>

namespace {

using namespace sinterbed::dem;

std::atomic<bool> g_interrupted{false};
std::atomic<int> g_signal{0};
extern "C" void onInterrupt(int sig)
{
    g_signal.store(sig);
    g_interrupted.store(true);
}

// The signals that end a long pour from outside: Ctrl-C, and SIGTERM from
// `kill`, timeout(1) or a batch scheduler. Each is turned into a checkpoint.
void catchStopSignals(bool on)
{
    for (int sig : {SIGINT, SIGTERM}) std::signal(sig, on ? onInterrupt : SIG_DFL);
}

struct PackOptions {
    std::string recipe;
    std::string output = "pack-out";
    std::string restart;
    int threads = 0;
    bool quiet = false;
    bool resume = false;
    bool fresh = false;
    bool deckOnly = false;
};

std::string duration(double s)
{
    if (!(s >= 0) || s > 1e7) return "--";
    const long t = static_cast<long>(s + 0.5);
    return t >= 3600 ? fmt::format("{}h{:02d}m", t / 3600, (t / 60) % 60) : fmt::format("{}m{:02d}s", t / 60, t % 60);
}

void printProgress(const Progress& pr, double wallElapsed, EtaEstimate& clock)
{
    const int width = 24;
    const int filled = static_cast<int>(pr.fractionDone * width);
    const char* phase[] = {"pouring", "draining", "settling", "done"};
    const double eta = clock.secondsLeft(pr.fractionDone, wallElapsed);
    std::fprintf(stderr, "\r[%s%s] %3.0f%% %-8s | %zu placed | bed %.1f mm | KE %.3e J | t %.4f s | ETA %s   ",
                 std::string(filled, '#').c_str(), std::string(width - filled, '-').c_str(), 100 * pr.fractionDone,
                 phase[static_cast<int>(pr.state.phase)], pr.sys.p.size(), 1e3 * pr.bedHeight, pr.kineticEnergy,
                 pr.sys.time, duration(eta).c_str());
    std::fflush(stderr);
}

// After a settle cut off by max_time: what is still faster than max_speed. Falling fines
// that carry next to none of the bed's mass are percolating through a skeleton at rest.
void printFastParticles(const DemSystem& sys, double maxSpeed)
{
    const MovingParticles m = movingParticles(sys.p, maxSpeed);
    if (m.count == 0) return;
    fmt::print(stderr, "  {} particle(s) at or above settle.max_speed: radii {:.3g}-{:.3g} mm, {:.2g} % of the bed's mass, "
                       "{} of them falling (within 60 degrees of straight down)\n",
               m.count, 1e3 * m.minRadius, 1e3 * m.maxRadius, 100 * m.massFraction, m.falling);
    if (m.massFraction < 1e-3 && 2 * m.falling > m.count)
        fmt::print(stderr, "  these are free fines falling through the bed's pores, which a full size distribution keeps "
                           "doing after its skeleton has come to rest (dem/README.md, \"Fines still falling when the bed "
                           "has come to rest\"): the porosity and the pressure drop do not depend on them. settle.fast_mass_fraction "
                           "(dem.settle_fast_mass_fraction in a run recipe) lets such fines end the settle\n");
}

// Where the pack starts: afresh, from OUTDIR's checkpoint (--resume) or from --restart's.
struct StartingPoint {
    std::string checkpoint; ///< the checkpoint read; empty afresh
    double wallBefore = 0;  ///< wall seconds of the pack's parts before that checkpoint
};

StartingPoint startingPoint(const PackOptions& o, const Recipe& recipe, const std::string& ckpt, DemSystem& sys,
                            PourSettle& pour)
{
    StartingPoint start{o.restart};
    if (o.fresh && start.checkpoint.empty() && std::filesystem::exists(ckpt)) {
        // Kept, not deleted: a checkpoint refused by mistake can still be resumed by hand.
        const std::string aside = ckpt + ".discarded";
        std::filesystem::rename(ckpt, aside);
        fmt::print("packing afresh; the earlier checkpoint was moved to {}\n", aside);
    } else if (o.resume && start.checkpoint.empty() && std::filesystem::exists(ckpt)) {
        try {
            start.wallBefore = readCheckpoint(ckpt, sys, pour.state(), recipe.text);
            start.checkpoint = ckpt;
        } catch (const DemError& e) {
            // Hours of packing are not thrown away on a guess: a damaged checkpoint, or one of
            // another recipe, is a question for the user.
            throw DemError(fmt::format("cannot resume from {}: {}. Add --fresh to pack afresh (the checkpoint is then "
                                       "kept as {}.discarded), or choose another output folder",
                                       ckpt, e.what(), ckpt));
        }
    } else if (!start.checkpoint.empty()) {
        start.wallBefore = readCheckpoint(start.checkpoint, sys, pour.state(), recipe.text);
    } else if (std::filesystem::exists(ckpt)) {
        throw DemError(fmt::format("{} exists (the checkpoint of an earlier pack in this folder): add --resume to "
                                   "continue it, or --fresh to pack afresh",
                                   ckpt));
    }
    return start;
}

// A stop signal during the pour: the state goes to a checkpoint and the process ends with
// 128 + the signal, saying how to resume.
[[noreturn]] void checkpointAndExit(const std::string& ckpt, const DemSystem& sys, const PourSettle& pour,
                                    RunMetadata& meta, double wallSeconds)
{
    meta.wallSeconds = wallSeconds;
    writeCheckpoint(ckpt, sys, pour.state(), meta);
    const int sig = g_signal.load();
    fmt::print(stderr, "\n{} at t = {:.6g} s (step {}): checkpoint written to {}; resume with "
                       "--restart {} (or --resume)\n",
               sig == SIGTERM ? "terminated (SIGTERM)" : "interrupted", sys.time, sys.stepCount, ckpt, ckpt);
    catchStopSignals(false);
    std::exit(128 + sig);
}

// Pours and settles to the end, with a checkpoint every recipe checkpoint_interval and the
// pour's snapshots; returns the wall seconds this part took.
double pourAndSettle(const PackOptions& o, const Recipe& recipe, DemSystem& sys, PourSettle& pour, RunMetadata& meta,
                     const std::string& ckpt, double wallBefore)
{
    catchStopSignals(true);
    const auto t0 = std::chrono::steady_clock::now();
    auto elapsed = [&] { return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count(); };
    const std::uint64_t ckptSteps =
        recipe.checkpointInterval > 0 ? std::max<std::uint64_t>(1, std::llround(recipe.checkpointInterval / sys.dt)) : 0;
    // The pour as a ParaView time series (recipe [output] snapshot_interval); a resumed pack
    // continues the frames of the part before its checkpoint.
    PourSnapshots snapshots(std::filesystem::path(o.output) / "pour", recipe.snapshotInterval, sys);
    EtaEstimate eta;
    bool done = false;
    while (!done) {
        const std::uint64_t nextCheckpoint = ckptSteps ? (sys.stepCount / ckptSteps + 1) * ckptSteps : ~0ull;
        done = pour.run(&g_interrupted,
                        o.quiet ? std::function<void(const Progress&)>{}
                                : [&](const Progress& pr) { printProgress(pr, elapsed(), eta); },
                        0.5, std::min(nextCheckpoint, snapshots.nextStep(sys)));
        snapshots.atStep(sys);
        if (g_interrupted.load()) checkpointAndExit(ckpt, sys, pour, meta, wallBefore + elapsed());
        if (!done && sys.stepCount == nextCheckpoint) {
            meta.wallSeconds = wallBefore + elapsed();
            writeCheckpoint(ckpt, sys, pour.state(), meta);
        }
    }
    snapshots.finish(sys);
    catchStopSignals(false);
    const double wall = elapsed();
    if (!o.quiet) std::fprintf(stderr, "\n");
    return wall;
}

// A settle cut off by max_time leaves a bed still moving: said here, and marked in bed.h5.
void warnUnsettled(const Recipe& recipe, const DemSystem& sys)
{
    fmt::print(stderr,
               "warning: the bed did not settle within settle.max_time = {:g} s: kinetic energy per particle "
               "{:.3g} J (settle.kinetic_energy_per_particle {:.3g}), largest speed {:.3g} m/s (settle.max_speed "
               "{:.3g}); bed.h5 marks it unsettled (/report settled = 0). Raise settle.max_time.\n",
               recipe.settle.maxTime, sys.kineticEnergy() / std::max<std::size_t>(1, sys.p.size()),
               recipe.settle.kineticEnergyPerParticle, sys.maxSpeed(), recipe.settle.maxSpeed);
    printFastParticles(sys, recipe.settle.maxSpeed);
}

// bed.h5, bed.vtp, the shaped granules' surfaces and the STL walls.
void writeBedFiles(const PackOptions& o, const Recipe& recipe, const DemSystem& sys, const BedReport& rep,
                   const ContactStats& cs, const RunMetadata& meta)
{
    writeBedHdf5((std::filesystem::path(o.output) / "bed.h5").string(), sys, rep, cs, meta);
    if (recipe.writeVtp) writeParticleVtp((std::filesystem::path(o.output) / "bed.vtp").string(), sys);
    // Shaped granules drawn as their bodies too (bed.vtp's points are their centres only), finely
    // enough to see the shape; a large bed coarser, to keep the file near 10 kB a granule or less.
    if (recipe.writeVtp && sys.p.oriented())
        writeGranuleSurfacesVtp((std::filesystem::path(o.output) / "bed_surfaces.vtp").string(), sys,
                                sys.p.size() <= 20000 ? 2 : 1);
    // Each STL wall beside the bed, in metres as the engine used it, for ParaView.
    for (std::size_t k = 0; k < recipe.meshWalls.size(); ++k)
        writeStlAscii((std::filesystem::path(o.output) / fmt::format("wall_{}.stl", k)).string(),
                      recipe.meshWalls[k].mesh->facets, fmt::format("walls_{}", k));
}

// Where this engine's wall time went (neighbour lists, forces, threads) and its memory.
void printEngineTimes(DemSystem& sys)
{
    fmt::print("force loop             {}\n", sys.forceLoop());
    fmt::print("wall time by phase     neighbour lists {:.1f} s ({} rebuilds), forces {:.1f} s, integration {:.1f} s, "
               "checks {:.1f} s\n",
               sys.phaseTimes.rebuild, sys.rebuilds, sys.phaseTimes.forces, sys.phaseTimes.integrate,
               sys.phaseTimes.checks);
    if (sys.phaseTimes.forceBusy.size() > 1) {
        std::string busy;
        for (double b : sys.phaseTimes.forceBusy) busy += fmt::format("{}{:.1f}", busy.empty() ? "" : " / ", b);
        fmt::print("force pass balance     {:.3f} (threads busy {} s of the pass's {:.1f} s)\n",
                   sys.phaseTimes.forceBalance(), busy, sys.phaseTimes.forces);
    }
    fmt::print("memory (engine)        {:.1f} MB ({:.0f} B/particle)\n", sys.memoryBytes() / 1e6,
               sys.memoryBytes() / std::max<double>(1, sys.p.size()));
}

void printRadialProfile(const BedReport& rep)
{
    fmt::print("radial porosity profile (distance from wall / d32, porosity):\n");
    for (std::size_t k = 0; k < rep.radial.size(); k += 5)
        fmt::print("  {:.2f} {:.4f}\n", rep.radial[k].position / rep.sauterDiameter, rep.radial[k].porosity);
}

// A recipe with this engine: build the system, start or resume, pour and settle, write the
// bed's files, print the summary.
void runNativePack(const PackOptions& o, const Recipe& recipe)
{
    const std::string ckpt = (std::filesystem::path(o.output) / "checkpoint.h5").string();
    const auto sysp = std::make_unique<DemSystem>();
    DemSystem& sys = *sysp;
    const std::string dtInfo = buildSystem(recipe, sys);
    const auto pourp = std::make_unique<PourSettle>(sys, recipe.pour, recipe.settle, recipe.sampler(), recipe.seed);
    PourSettle& pour = *pourp;
    RunMetadata meta{recipe.text, o.recipe, recipe.seed, 0.0, omp_get_max_threads()};
    // A resumed pack counts its wall time on from the checkpoint's: bed.h5 gives the whole pack's.
    const StartingPoint start = startingPoint(o, recipe, ckpt, sys, pour);
    const double wallBefore = start.wallBefore;
    if (!start.checkpoint.empty())
        fmt::print("restarted from {} at t = {:.6g} s (step {}, {} particles; {:.2f} s of wall time before)\n",
                   start.checkpoint, sys.time, sys.stepCount, sys.p.size(), wallBefore);
    std::filesystem::create_directories(o.output);
    fmt::print("sinterbed pack: {} -> {}/ with {} thread(s); {}\n", o.recipe, o.output, omp_get_max_threads(), dtInfo);
    const std::uint64_t steps0 = sys.particleSteps;
    const double wall = pourAndSettle(o, recipe, sys, pour, meta, ckpt, wallBefore);
    meta.wallSeconds = wallBefore + wall;
    meta.settled = pour.settleCriteriaMet();
    if (!meta.settled) warnUnsettled(recipe, sys);
    writeCheckpoint(ckpt, sys, pour.state(), meta);
    const BedReport rep = analyseBed(sys.p, 0.0, 0.0, 0.5 * recipe.potDiameter, 0.0);
    const ContactStats cs = sys.contactStats();
    writeBedFiles(o, recipe, sys, rep, cs, meta);
    const int threads = omp_get_max_threads();
    const std::string wallTime =
        wallBefore > 0 ? fmt::format("{:.2f} s ({} thread(s)); {:.2f} s with the parts before the restart", wall,
                                     threads, wallBefore + wall)
                       : fmt::format("{:.2f} s ({} thread(s))", wall, threads);
    sinterbed::app::printPackSummary(
        {sys, recipe, rep, cs, meta.settled, wallTime, (sys.particleSteps - steps0) / std::max(wall, 1e-9)});
    printEngineTimes(sys);
    printRadialProfile(rep);
}

void runPack(const PackOptions& o)
{
    const sinterbed::app::OutputLock lock(o.output);
    if (o.threads > 0) omp_set_num_threads(o.threads);
    const Recipe recipe = loadRecipe(o.recipe);
    if (o.deckOnly && recipe.engine.kind != "lammps")
        throw DemError(fmt::format("--deck-only writes a LAMMPS deck: {} has engine.kind = \"{}\", allowed \"lammps\"",
                                   o.recipe, recipe.engine.kind));
    if (recipe.engine.kind == "lammps") {
        if (!o.restart.empty())
            throw DemError("--restart is for this engine's checkpoints; a recipe with engine.kind = \"lammps\" packs "
                           "afresh (--fresh) in OUTDIR/lammps/");
        sinterbed::app::runLammpsPack(recipe, {o.recipe, o.output, o.quiet, o.fresh, o.resume, o.deckOnly});
        return;
    }
    runNativePack(o, recipe);
}

} // namespace

void addPackCommand(CLI::App& app)
{
    auto o = std::make_shared<PackOptions>();
    CLI::App* cmd = app.add_subcommand("pack", "pour and settle particles in the pot (DEM)");
    cmd->add_option("RECIPE", o->recipe, "pack recipe (TOML)")->required()->check(CLI::ExistingFile);
    cmd->add_option("-o,--output", o->output, "output folder (bed.h5, bed.vtp, checkpoint.h5)");
    cmd->add_option("--threads", o->threads, "OpenMP threads (0 = OMP_NUM_THREADS or all)")->check(CLI::NonNegativeNumber);
    auto* restart = cmd->add_option("--restart", o->restart, "continue from this checkpoint")->check(CLI::ExistingFile);
    cmd->add_flag("--resume", o->resume,
                  "continue from OUTPUT/checkpoint.h5 (an interrupted or killed pack); pack afresh where there is "
                  "none. A damaged checkpoint, or one of another recipe, stops the pack (see --fresh)")
        ->excludes(restart);
    cmd->add_flag("--fresh", o->fresh,
                  "pack afresh even where OUTPUT holds a checkpoint (it is kept as checkpoint.h5.discarded)")
        ->excludes(restart);
    cmd->add_flag("-q,--quiet", o->quiet, "no progress bar");
    cmd->add_flag("--deck-only", o->deckOnly,
                  "engine.kind = \"lammps\": write OUTPUT/lammps/ (the deck and its batches) and stop, to run it by hand "
                  "or in a cluster job (mpirun -np N lmp -in in.pack there); the same command with --resume then reads "
                  "the finished bed back");
    cmd->callback([o] { runPack(*o); });
}
