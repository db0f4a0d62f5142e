#include "lammps_pack.hpp"

#include "child_process.hpp"
#include "pack_summary.hpp"
#include "sinterbed/dem/bed_analysis.hpp"
#include "sinterbed/dem/io/bed_file.hpp"
#include "sinterbed/dem/io/vtp_writer.hpp"
#include "sinterbed/dem/lammps/lammps_deck.hpp"
#include "sinterbed/dem/lammps/lammps_dump.hpp"
#include "sinterbed/dem/lammps/lammps_mapping.hpp"

#include <fmt/format.h>
#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <fstream>
#include <sstream>
#include <thread>
#include <vector>

namespace sinterbed::app {
namespace {

namespace fs = std::filesystem;
using namespace sinterbed::dem;

// In OUTDIR/lammps/: the recipe the pack was made from, and its wall time when run from here.
const char* const recipeCopy = "recipe.toml";
const char* const wallSecondsFile = "wall_seconds.txt";

// The LAMMPS output as it is written: the deck's "SINTERBED ..." lines become the progress
// line, and the time-stepping wall time ("Loop time of") and particle-steps are summed.
class LammpsOutput {
public:
    explicit LammpsOutput(fs::path file) : file_(std::move(file)) {}
    void poll(bool quiet)
    {
        std::ifstream in(file_);
        if (!in) return;
        in.seekg(offset_);
        std::string line;
        while (std::getline(in, line)) {
            if (in.eof()) break; // a line still being written: read it whole next time
            offset_ += static_cast<std::streamoff>(line.size() + 1);
            take(line, quiet);
        }
    }
    double loopSeconds() const { return loopSeconds_; }
    /// LAMMPS' own "Total wall time: h:mm:ss" (0 when absent).
    double totalWallSeconds() const { return totalWall_; }
    double particleSteps() const { return particleSteps_; }
    bool reachedMaxTime() const { return maxTime_; }
    bool ranOutOfBatches() const { return outOfBatches_; }
    /// Atoms LAMMPS reports lost ("Lost atoms: original N current M"), the largest shortfall seen.
    long lostAtoms() const { return lost_; }
    /// The deck's line when the bed reached the pour zone (empty if it did not).
    const std::string& zoneFull() const { return zoneFull_; }

private:
    void take(const std::string& line, bool quiet)
    {
        // "Loop time of 1.2 on 2 procs for 300 steps with 1234 atoms"
        double t = 0, steps = 0, atoms = 0;
        int procs = 0;
        if (std::sscanf(line.c_str(), "Loop time of %lf on %d procs for %lf steps with %lf atoms", &t, &procs, &steps,
                        &atoms) == 4) {
            loopSeconds_ += t;
            particleSteps_ += steps * atoms;
        }
        int h = 0, m = 0, sec = 0;
        if (std::sscanf(line.c_str(), "Total wall time: %d:%d:%d", &h, &m, &sec) == 3) totalWall_ = 3600.0 * h + 60.0 * m + sec;
        long was = 0, now = 0;
        if (const auto at = line.find("Lost atoms: original"); at != std::string::npos &&
            std::sscanf(line.c_str() + at, "Lost atoms: original %ld current %ld", &was, &now) == 2)
            lost_ = std::max(lost_, was - now);
        if (line.rfind("SINTERBED settle reached max_time", 0) == 0) maxTime_ = true;
        if (line.rfind("SINTERBED the bed reached the pour zone", 0) == 0) zoneFull_ = line.substr(10);
        if (line.rfind("SINTERBED pour ran out of batches", 0) == 0) outOfBatches_ = true;
        if (!quiet && line.rfind("SINTERBED ", 0) == 0) {
            std::fprintf(stderr, "\r[lammps] %-110s", line.substr(10).c_str());
            std::fflush(stderr);
        }
    }
    fs::path file_;
    std::streamoff offset_ = 0;
    double loopSeconds_ = 0, particleSteps_ = 0, totalWall_ = 0;
    bool maxTime_ = false, outOfBatches_ = false;
    long lost_ = 0;
    std::string zoneFull_;
};

std::string lastLines(const fs::path& file, std::size_t n)
{
    std::ifstream in(file);
    std::vector<std::string> lines;
    for (std::string l; std::getline(in, l);) lines.push_back(l);
    std::string out;
    for (std::size_t k = lines.size() > n ? lines.size() - n : 0; k < lines.size(); ++k) out += "  " + lines[k] + "\n";
    return out;
}

std::vector<std::string> lammpsCommand(int ranks, const std::string& deck, const std::string& log)
{
    std::vector<std::string> argv;
    if (ranks > 1) {
        argv = {"mpirun", "-np", std::to_string(ranks)};
        // Open MPI refuses root without these; a container or CI runner is often root.
        if (geteuid() == 0) argv.push_back("--allow-run-as-root");
        // Open MPI counts physical cores as its slots: a 2-rank pack on one core with two
        // hardware threads would be refused without this.
        argv.push_back("--oversubscribe");
    }
    argv.insert(argv.end(), {"lmp", "-in", deck, "-log", log});
    return argv;
}

// The screen outputs of a pack's parts in order: lmp.out, then lmp.1.out, lmp.2.out, ... of the
// parts resumed from checkpoints.
std::vector<fs::path> outputParts(const fs::path& dir)
{
    std::vector<fs::path> parts;
    if (fs::exists(dir / "lmp.out")) parts.push_back(dir / "lmp.out");
    for (int k = 1; fs::exists(dir / fmt::format("lmp.{}.out", k)); ++k) parts.push_back(dir / fmt::format("lmp.{}.out", k));
    return parts;
}

// The time stepping (s) and particle-steps over every part's output in DIR.
std::pair<double, double> summedParts(const fs::path& dir)
{
    double loopSeconds = 0, particleSteps = 0;
    for (const auto& part : outputParts(dir)) {
        LammpsOutput earlier(part);
        earlier.poll(true);
        loopSeconds += earlier.loopSeconds();
        particleSteps += earlier.particleSteps();
    }
    return {loopSeconds, particleSteps};
}

// Runs one part of the pack (ARGV in DIR, its screen to SCREEN, progress from it); returns the
// wall seconds, or throws naming the end of its output.
double runPart(const std::vector<std::string>& argv, const fs::path& dir, const fs::path& screen, bool quiet,
               LammpsOutput& output)
{
    fmt::print("running {} in {}\n", displayCommand(argv), dir.string());
    std::fflush(stdout);
    std::atomic<bool> running{true};
    std::thread watcher([&] {
        while (running.load()) {
            output.poll(quiet);
            std::this_thread::sleep_for(std::chrono::milliseconds(500));
        }
    });
    const auto t0 = std::chrono::steady_clock::now();
    ChildResult res;
    try {
        res = runChild(argv, ChildOptions{dir, screen});
    } catch (const std::runtime_error& e) {
        running = false;
        watcher.join();
        throw std::runtime_error(fmt::format("{}; LAMMPS comes from Debian's lammps package (scripts/bootstrap.sh "
                                             "installs it) and MPI runs from openmpi-bin",
                                             e.what()));
    }
    running = false;
    watcher.join();
    output.poll(true);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    if (!quiet) std::fprintf(stderr, "\n");
    if (!output.zoneFull().empty())
        throw DemError(fmt::format("LAMMPS stopped: {} (pour.zone_bottom is below the bed the pour builds; this engine's "
                                   "pour would wait for room there forever): raise the pour zone, lower the target, or "
                                   "give pour.follow_gap",
                                   output.zoneFull()));
    if (res.stopSignal)
        throw DemError(fmt::format("LAMMPS was stopped (signal {}) in {}; its last checkpoint is there: the same "
                                   "command with --resume continues from it",
                                   res.stopSignal, dir.string()));
    if (!res.ok())
        throw DemError(fmt::format("LAMMPS ({}) {} in {}; the end of {}:\n{}", displayCommand(argv),
                                   res.signal ? fmt::format("was ended by signal {}", res.signal)
                                              : fmt::format("exited with code {}", res.exitCode),
                                   dir.string(), screen.string(), lastLines(screen, 15)));
    return wall;
}

// The particles of DIR/bed.dump into SYS, at the dump's step.
void addDumpedBed(const Recipe& r, DemSystem& sys, const fs::path& dir, double particleSteps)
{
    const lammps::Dump dump = lammps::readDump(dir / "bed.dump");
    const auto mat = static_cast<std::uint16_t>(r.particleMaterial);
    for (const auto& a : dump.atoms) {
        const std::uint32_t i = sys.addParticle(mat, a.radius, a.x, a.v);
        sys.p.w[i] = a.omega;
        // Both engines give a sphere its mass from the material's density: a mismatch means the
        // dump is not this recipe's.
        if (std::abs(sys.p.mass[i] / a.mass - 1) > 1e-9)
            throw DemError(fmt::format("{}: atom {} has mass {:.9g} kg, but a sphere of radius {:.9g} m of \"{}\" has "
                                       "{:.9g} kg: the dump is not of this recipe",
                                       (dir / "bed.dump").string(), a.id, a.mass, a.radius, r.materials[mat].name,
                                       sys.p.mass[i]));
    }
    sys.stepCount = dump.timestep;
    sys.time = dump.timestep * sys.dt;
    sys.particleSteps = static_cast<std::uint64_t>(particleSteps);
    sys.rebuildNeighbors();
}

// The bed LAMMPS left in DIR/bed.dump as this engine's bed.h5, bed.vtp and summary.
void importBed(const Recipe& r, const LammpsPackOptions& o, DemSystem& sys, const fs::path& dir,
               const LammpsOutput& output, double wall)
{
    // output: the part that wrote bed.dump (log.lammps of a deck run by hand); the time
    // stepping and particle-steps are every part's.
    auto [loopSeconds, particleSteps] = summedParts(dir);
    if (loopSeconds == 0) loopSeconds = output.loopSeconds(), particleSteps = output.particleSteps();
    // The batches hold a count or mass target exactly, so using them all is that target reached
    // (less any atoms LAMMPS lost); a height target not reached by then is a failure.
    if (output.ranOutOfBatches() && r.pour.targetCount == 0 && r.pour.targetMass == 0)
        throw DemError(fmt::format("the LAMMPS pour in {} used all its batches without reaching pour.target_height = "
                                   "{:g} m: the bed holds more than {:g} of solid per volume",
                                   dir.string(), r.pour.targetHeight, 0.75));
    if (output.lostAtoms() > 0)
        fmt::print(stderr, "warning: LAMMPS lost {} atom(s) out of the box during the pack (through a wall)\n",
                   output.lostAtoms());
    addDumpedBed(r, sys, dir, particleSteps);

    RunMetadata meta{r.text, o.recipePath, r.seed, wall, r.engine.ranks};
    meta.settled = !output.reachedMaxTime();
    const BedReport rep = analyseBed(sys.p, 0.0, 0.0, 0.5 * r.potDiameter, 0.0);
    const ContactStats cs = sys.contactStats();
    writeBedHdf5((o.output / "bed.h5").string(), sys, rep, cs, meta);
    if (r.writeVtp) writeParticleVtp((o.output / "bed.vtp").string(), sys);
    if (!meta.settled)
        fmt::print(stderr, "warning: the LAMMPS settle did not get below its thresholds within settle.max_time = {:g} s; "
                           "bed.h5 marks the bed unsettled\n",
                   r.settle.maxTime);
    fmt::print("engine                 LAMMPS ({} MPI rank(s)), deck {}\n", r.engine.ranks, (dir / "in.pack").string());
    printPackSummary({sys, r, rep, cs, meta.settled,
                      fmt::format("{:.2f} s (LAMMPS' time stepping {:.2f} s)", wall, loopSeconds),
                      particleSteps / std::max(loopSeconds, 1e-9), false});
}

// A finished pack in DIR (run here, or by hand from --deck-only) read back without running again.
void readBackFinished(const Recipe& r, const LammpsPackOptions& o, DemSystem& sys, const fs::path& dir)
{
    // Finished here (lmp.out, wall_seconds.txt) or by hand (log.lammps, its own wall time).
    fmt::print("reading back the finished LAMMPS pack in {}\n", dir.string());
    const fs::path wallFile = dir / wallSecondsFile;
    const bool here = fs::exists(wallFile);
    const auto parts = outputParts(dir);
    LammpsOutput output(here && !parts.empty() ? parts.back() : dir / "log.lammps");
    output.poll(true);
    double wall = here ? 0 : output.totalWallSeconds();
    if (here) std::ifstream(wallFile) >> wall;
    importBed(r, o, sys, dir, output, wall);
}

// Continues the pack in DIR from its last checkpoint; the parts before it count their time stepping.
void resumeFromCheckpoint(const Recipe& r, const LammpsPackOptions& o, DemSystem& sys, const fs::path& dir,
                          const lammps::DeckStart& checkpoint)
{
    const auto parts = outputParts(dir);
    const double before = summedParts(dir).first;
    const auto deck = lammps::writeLammpsResumeDeck(r, sys.dt, dir, checkpoint);
    fmt::print("resuming the LAMMPS pack in {} from {} at {} {}\n", dir.string(), checkpoint.restartFile,
               checkpoint.settling ? "settle chunk" : "pour batch",
               checkpoint.settling ? checkpoint.nextChunk : checkpoint.nextBatch);
    const fs::path screen = dir / fmt::format("lmp.{}.out", parts.size());
    LammpsOutput output(screen);
    const double wall =
        before + runPart(lammpsCommand(r.engine.ranks, "in.resume", fmt::format("log.{}.lammps", parts.size())), dir,
                         screen, o.quiet, output);
    std::ofstream(dir / wallSecondsFile) << fmt::format("{:.17g}\n", wall);
    importBed(r, o, sys, dir, output, wall);
}

// An earlier pack in DIR: refused, read back, resumed, or cleared to pack afresh. Returns
// whether it finished the pack.
bool continueEarlierPack(const Recipe& r, const LammpsPackOptions& o, DemSystem& sys, const fs::path& dir)
{
    std::ifstream in(dir / recipeCopy);
    std::stringstream earlier;
    earlier << in.rdbuf();
    const bool same = in && sameRecipeInputs(earlier.str(), r.text);
    if (!o.resume && !o.fresh)
        throw DemError(fmt::format("{} holds an earlier LAMMPS pack: add --resume to continue it or read a finished "
                                   "one back, or --fresh to pack afresh",
                                   dir.string()));
    if (!same && !o.fresh)
        throw DemError(fmt::format("{} holds a LAMMPS pack of another recipe: add --fresh to pack afresh, or choose "
                                   "another output folder",
                                   dir.string()));
    if (!o.fresh && fs::exists(dir / "bed.dump") && !o.deckOnly) {
        readBackFinished(r, o, sys, dir);
        return true;
    }
    const auto checkpoint = lammps::readCheckpoint(dir);
    if (!o.fresh && !o.deckOnly && checkpoint) {
        resumeFromCheckpoint(r, o, sys, dir, *checkpoint);
        return true;
    }
    if (!o.fresh && fs::exists(dir / "in.pack") && !fs::exists(dir / "lmp.out")) {
        if (!o.deckOnly)
            throw DemError(fmt::format("{} holds a LAMMPS deck written by --deck-only without a finished bed.dump: run "
                                       "it there (lmp -in in.pack, or mpirun -np N lmp -in in.pack) and read it back "
                                       "with --resume, or add --fresh to pack here",
                                       dir.string()));
    } else if (!o.fresh) {
        fmt::print("the LAMMPS pack in {} stopped before its first checkpoint; it is packed again from the start\n",
                   dir.string());
    }
    fs::remove_all(dir);
    return false;
}

// A new pack in DIR: the recipe's copy and the deck, then LAMMPS run on it (unless --deck-only).
void packAfresh(const Recipe& r, const LammpsPackOptions& o, DemSystem& sys, const fs::path& dir,
                const std::string& dtInfo)
{
    fs::create_directories(dir);
    std::ofstream(dir / recipeCopy) << r.text;
    const auto deck = lammps::writeLammpsDeck(r, sys.dt, dir);
    fmt::print("sinterbed pack: {} -> {}/ with LAMMPS on {} MPI rank(s); {}\n", o.recipePath, o.output.string(),
               r.engine.ranks, dtInfo);
    fmt::print("LAMMPS deck {}: {} batches of the pour ({} particles, {:.4g} kg prepared), a batch every {:.4g} s "
               "({} steps)\n",
               deck.input.string(), deck.batches, deck.particlesPrepared, deck.massPrepared, deck.batchInterval,
               deck.stepsPerBatch);
    const auto argv = lammpsCommand(r.engine.ranks, "in.pack", "log.lammps");
    if (o.deckOnly) {
        fmt::print("run it in {} with {} (or under the cluster's MPI launcher), then read the bed back with\n"
                   "  sinterbed pack {} -o {} --resume\n",
                   dir.string(), displayCommand(argv), o.recipePath, o.output.string());
        return;
    }
    const fs::path screen = dir / "lmp.out";
    LammpsOutput output(screen);
    const double wall = runPart(argv, dir, screen, o.quiet, output);
    std::ofstream(dir / wallSecondsFile) << fmt::format("{:.17g}\n", wall);
    importBed(r, o, sys, dir, output, wall);
}

} // namespace

void runLammpsPack(const Recipe& r, const LammpsPackOptions& o)
{
    lammps::requireLammpsSupport(r); // before any work: every refusal, by name
    DemSystem sys;
    const std::string dtInfo = buildSystem(r, sys);
    const fs::path dir = fs::absolute(o.output / "lammps");
    if (fs::exists(dir) && continueEarlierPack(r, o, sys, dir)) return;
    packAfresh(r, o, sys, dir, dtInfo);
}

}  // namespace sinterbed::app
