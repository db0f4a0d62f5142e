// `sinterbed run [RECIPE]`: the whole pipeline in one output folder:
// granulation (a run recipe's blend and material become a DEM pack recipe),
// packing (sinterbed pack), the coupled pot-grate case (sinterbed flow
// --bed-file), then a summary and PNG plots. RECIPE is a run recipe
// (app/run_recipe.hpp; default: openfoam_case/recipes/base_case.toml) or a
// DEM pack recipe (dem/README.md).
#include "case_options.hpp"
#include "commands.hpp"
#include "run_recipe.hpp"
#include "sinterbed/dem/io/bed_file.hpp"
#include "sinterbed/dem/recipe.hpp"

#include <fmt/core.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <sstream>
#include <stdexcept>

namespace {

double seconds(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

std::string quote(const std::string& s) { return "'" + s + "'"; }

// The stage being run, and the stop signal this process was sent while it ran.
volatile std::sig_atomic_t g_childPid = 0;
volatile std::sig_atomic_t g_stopSignal = 0;
extern "C" void forwardStopSignal(int sig)
{
    g_stopSignal = sig;
    if (g_childPid > 0) kill(static_cast<pid_t>(g_childPid), sig);
}

// Runs one stage and waits for it. A SIGTERM or SIGHUP sent to `sinterbed run` alone (kill,
// a batch scheduler, a closed session) used to end this process and leave its pack running
// on, unseen, beside the next attempt; std::system also ignored Ctrl-C here. The signal is now
// passed on, so the pack writes its checkpoint and exits, and then so does this process, with
// 128 + the signal and how to continue.
void runOrThrow(const std::string& cmd, const std::string& what, const std::string& out)
{
    std::fflush(stdout);  // our progress lines before the child's output
    std::fflush(stderr);
    const pid_t pid = fork();
    if (pid < 0) throw std::runtime_error(what + ": cannot start a process: " + cmd);
    if (pid == 0) {
        // exec: the shell becomes the stage itself, so the signal passed on reaches it
        const std::string line = "exec " + cmd;
        execl("/bin/sh", "sh", "-c", line.c_str(), static_cast<char*>(nullptr));
        _exit(127);
    }
    g_childPid = pid;
    struct sigaction forward {}, previous[3];
    forward.sa_handler = forwardStopSignal;
    sigemptyset(&forward.sa_mask);
    const int stops[3] = {SIGINT, SIGTERM, SIGHUP};
    for (int k = 0; k < 3; ++k) sigaction(stops[k], &forward, &previous[k]);
    int status = 0;
    while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
    }
    g_childPid = 0;
    for (int k = 0; k < 3; ++k) sigaction(stops[k], &previous[k], nullptr);
    if (g_stopSignal != 0) {
        const int sig = g_stopSignal;
        std::fflush(stdout);
        fmt::print(stderr, "\nsinterbed run: stopped by signal {} during {}; run the same command again to continue "
                           "(a pack resumes from its checkpoint in {}/bed)\n",
                   sig, what, out);
        std::exit(128 + sig);
    }
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) throw std::runtime_error(what + " failed: " + cmd);
}

// The whole pack's wall time, resumed parts included (bed.h5 /report wall_time); what this
// call measured when the bed file has none.
double packWallTime(const std::string& bed, double measured)
{
    try {
        return sinterbed::dem::bedPackWallTime(bed);
    } catch (const std::exception&) {
        return measured;
    }
}

}  // namespace

void addRunCommand(CLI::App& app)
{
    struct Options {
        std::string recipe = std::string(SINTERBED_SOURCE_DIR) + "/openfoam_case/recipes/base_case.toml";
        std::string out = "sinterbed-run", bed, flowArgs;
        int threads = 0, np = 1;
        double velocity = 0;
        bool suction = false;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand(
        "run", "granulate and pack a blend, run the coupled pot-grate flow, report dP, flow, JPU and plots");
    cmd->add_option("recipe", o->recipe,
                    "run recipe (TOML with [granulation]; see openfoam_case/recipes/) or a DEM pack recipe")
        ->check(CLI::ExistingFile)
        ->capture_default_str();
    cmd->add_option("-o,--output", o->out, "output folder")->capture_default_str();
    cmd->add_option("--bed-file", o->bed, "reuse this packed bed (HDF5) instead of packing")->check(CLI::ExistingFile);
    cmd->add_option("--threads", o->threads, "DEM threads (default: all cores)");
    cmd->add_option("--np", o->np, "MPI ranks for the flow solver")->check(CLI::Range(1, 1024));
    cmd->add_option("--velocity", o->velocity, "superficial air velocity, m/s (velocity drive)");
    cmd->add_flag("--suction", o->suction, "run at the 1000 mm H2O set point (answer: flow and JPU)");
    cmd->add_option("--flow-args", o->flowArgs, "further options for `sinterbed flow`, quoted");
    cmd->callback([o] {
        namespace fs = std::filesystem;
        const fs::path out = fs::absolute(o->out);
        std::string packRecipe = o->recipe;
        double velocity = o->velocity, cellSize = 0;
        bool suction = o->suction;
        auto t0 = std::chrono::steady_clock::now();
        std::string runJson = fmt::format("{{\n  \"recipe\": \"{}\",\n", fs::absolute(o->recipe).string());  // inputs, for the report
        if (sinterbed::app::isRunRecipe(o->recipe)) {
            const auto run = sinterbed::app::loadRunRecipe(o->recipe);  // validates, names bad fields
            const auto granules = sinterbed::app::prepareGranules(run);
            fs::create_directories(out);
            packRecipe = (out / "pack_recipe.toml").string();
            std::ofstream(packRecipe) << sinterbed::app::packRecipeToml(run, granules);
            fmt::print("[0/3] granulation: blend {}, material {}{}: Sauter mean {:.3f} mm (blend) -> {:.3f} mm packed; "
                       "DEM recipe {}\n",
                       run.blend, granules.material.name,
                       run.cutSize > 0 ? fmt::format(", cut at {:g} mm", run.cutSize * 1e3) : std::string(),
                       granules.sauterFull * 1e3, granules.sauterUsed * 1e3, packRecipe);
            if (!o->suction && !(o->velocity > 0)) {
                suction = run.suction;
                velocity = run.suction ? 0 : run.velocity;
            }
            cellSize = run.cellSize;
            runJson += fmt::format(
                "  \"blend\": \"{}\",\n  \"material\": \"{}\",\n  \"cut_m\": {},\n"
                "  \"coarse_graining\": {},\n  \"within_class\": \"{}\",\n  \"seed\": {},\n  \"pot_diameter_m\": {},\n"
                "  \"fill_height_m\": {},\n  \"young_modulus_pa\": {},\n  \"force_fraction\": {},\n",
                run.blend, run.material, run.cutSize, run.coarseGraining, run.withinClass, run.seed, run.potDiameter,
                run.bedHeight, run.youngModulus ? fmt::format("{}", *run.youngModulus) : "null",
                run.forceFraction ? fmt::format("{}", *run.forceFraction) : "null");
        }
        const double granulateSeconds = seconds(t0);
        runJson += fmt::format("  \"velocity_m_s\": {},\n  \"suction\": {}\n}}\n", suction ? 0.0 : velocity,
                               suction ? "true" : "false");
        const auto recipe = sinterbed::dem::loadRecipe(packRecipe);  // validates, names bad fields
        fs::create_directories(out);
        const std::string self = (buildDirOfThisProgram() / "bin/sinterbed").string();

        t0 = std::chrono::steady_clock::now();
        std::string bed = o->bed;
        double packSeconds = 0;
        if (bed.empty()) {
            fmt::print("[1/3] packing {} -> {}/bed\n", packRecipe, out.string());
            // --resume: a pack that was interrupted or killed in this folder
            // continues from its checkpoint (same recipe only), so rerunning
            // the same command loses nothing.
            std::string c = quote(self) + " pack " + quote(packRecipe) + " -o " + quote((out / "bed").string()) +
                            " --resume";
            if (o->threads > 0) c += " --threads " + std::to_string(o->threads);
            runOrThrow(c, "packing", out.string());
            bed = (out / "bed/bed.h5").string();
            packSeconds = packWallTime(bed, seconds(t0));
        } else {
            fs::create_directories(out / "bed");
            fs::copy_file(bed, out / "bed/bed.h5", fs::copy_options::overwrite_existing);
            bed = (out / "bed/bed.h5").string();
            fmt::print("[1/3] reusing the packed bed {}\n", o->bed);
        }

        t0 = std::chrono::steady_clock::now();
        fmt::print("[2/3] coupled flow in {}/case\n", out.string());
        std::string c = quote(self) + " flow -o " + quote((out / "case").string()) + " --bed-file " + quote(bed) +
                        fmt::format(" --diameter-mm {} --np {}", recipe.potDiameter * 1e3, o->np);
        if (suction) c += " --drive suction";
        else if (velocity > 0) c += fmt::format(" --velocity {}", velocity);
        if (cellSize > 0) c += fmt::format(" --cell-size-mm {}", cellSize * 1e3);
        if (!o->flowArgs.empty()) c += " " + o->flowArgs;
        runOrThrow(c, "the flow stage", out.string());
        const double flowSeconds = seconds(t0);

        std::ofstream(out / "run.json") << runJson;
        {
            std::ofstream js(out / "timings.json");
            js << fmt::format("{{\n  \"granulation_seconds\": {:.3f},\n  \"pack_seconds\": {:.2f},\n  \"flow_seconds\": {:.2f}\n}}\n",
                              granulateSeconds, packSeconds, flowSeconds);
        }
        fmt::print("[3/3] report\n");
        runOrThrow(quote(self) + " report " + quote(out.string()), "the report", out.string());
        fmt::print("stage times: pack {:.1f} s, flow {:.1f} s; outputs in {}\n", packSeconds, flowSeconds, out.string());
    });
}
