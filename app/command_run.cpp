// `sinterbed run [RECIPE]`: the whole pipeline in one output folder:
// granulation (a run recipe's blend and material become a DEM pack recipe),
// packing (sinterbed pack), the coupled pot-grate case (sinterbed flow
// --bed-file), then a summary and PNG plots (sinterbed report). RECIPE is a run
// recipe (app/run_recipe.hpp; default: openfoam_case/recipes/base_case.toml) or
// a DEM pack recipe (dem/README.md). With --seeds N, N packings of the same
// recipe go to OUT/seed-1 ... OUT/seed-N and the report gives their spread.
#include "app_paths.hpp"
#include "child_process.hpp"
#include "commands.hpp"
#include "output_lock.hpp"
#include "run_inputs.hpp"
#include "run_recipe.hpp"
#include "sinterbed/dem/io/bed_file.hpp"
#include "sinterbed/dem/lammps/lammps_mapping.hpp"
#include "sinterbed/dem/recipe.hpp"
#include "sinterbed/foamcase/pot_grate_case.hpp"

#include <fmt/core.h>
#include <nlohmann/json.hpp>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <tuple>
#include <utility>

namespace {

namespace fs = std::filesystem;
using sinterbed::app::runChild;

double seconds(std::chrono::steady_clock::time_point t0)
{
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}

struct RunOptions {
    std::string recipe = (sinterbed::app::dataDir() / "openfoam_case/recipes/base_case.toml").string();
    std::string out = "sinterbed-run", bed, flowArgs;
    int threads = 0, np = 1, seeds = 1;
    double velocity = 0;
    bool suction = false, fresh = false;
};

// Runs one stage. A stop signal passed on to it ends this process too, with 128 + the signal and
// how to continue; a failed stage throws, naming the command as a user could rerun it.
void runStage(const std::vector<std::string>& argv, const std::string& what, const fs::path& out)
{
    const auto r = runChild(argv);
    if (r.stopSignal != 0) {
        fmt::print(stderr, "\nsinterbed run: stopped by signal {} during {}; run the same command again to continue "
                           "(a pack resumes from its checkpoint in {}/bed)\n",
                   r.stopSignal, what, out.string());
        std::exit(128 + r.stopSignal);
    }
    if (!r.ok())
        throw std::runtime_error(fmt::format("{} failed ({}): {}", what,
                                             r.signal ? fmt::format("signal {}", r.signal)
                                                      : fmt::format("exit code {}", r.exitCode),
                                             sinterbed::app::displayCommand(argv)));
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

std::vector<std::string> splitWords(const std::string& s)
{
    std::istringstream in(s);
    std::vector<std::string> words;
    for (std::string w; in >> w;) words.push_back(w);
    return words;
}

// The further options for the flow stage. Those that run sets itself, or that the report's set point
// is computed with (the drag and the sphericity, read from the recipe's [flow]), are refused: given
// here they would change the flow while the report stated the recipe's values.
std::vector<std::string> checkedFlowArgs(const std::string& flowArgs)
{
    static const char* const ruled[] = {"--drag", "--ergun-preset", "--ergun-A", "--ergun-B", "--sphericity",
                                        "--velocity", "--drive", "--suction-mmH2O", "--bed-file", "--diameter-mm",
                                        "--coupling", "-o", "--output"};
    std::vector<std::string> words = splitWords(flowArgs);
    for (const std::string& w : words)
        for (const char* option : ruled)
            if (w == option || w.rfind(std::string(option) + "=", 0) == 0)
                throw std::invalid_argument(fmt::format(
                    "--flow-args {}: run sets it itself or reports with it; give the drag, the sphericity, the "
                    "drive and the coupling in the run recipe's [flow] table (or --velocity / --suction of run), or "
                    "run `sinterbed flow` on the bed",
                    option));
    return words;
}

void writeJson(const fs::path& file, const nlohmann::json& j) { std::ofstream(file) << j.dump(2) << "\n"; }

// What the granulation hands on to the pack and flow stages (from the command line for a DEM
// pack recipe).
struct RunPlan {
    std::string packRecipe;
    double velocity = 0;
    std::optional<double> cellSize;
    bool suction = false;
    std::optional<double> suctionPa;
    std::vector<std::string> dragArgs, twoWayArgs;
    nlohmann::json runJson;  // the inputs, for the report
};

// The flow's drag options of a run recipe. They are checked now, by the case's own rules, not
// after the pack.
std::vector<std::string> dragArguments(const sinterbed::app::RunRecipe& run, const std::string& recipePath)
{
    std::vector<std::string> args;
    if (!run.drag.empty()) args.insert(args.end(), {"--drag", run.drag});
    if (!run.ergunPreset.empty()) args.insert(args.end(), {"--ergun-preset", run.ergunPreset});
    if (run.sphericity) args.insert(args.end(), {"--sphericity", fmt::format("{}", *run.sphericity)});
    if (args.empty()) return args;
    sinterbed::foamcase::CaseSpec flowCheck;
    if (!run.drag.empty()) flowCheck.flow.drag = run.drag;
    flowCheck.flow.ergunPreset = run.ergunPreset;
    try {
        sinterbed::foamcase::validate(flowCheck);
    } catch (const std::invalid_argument& e) {
        throw std::invalid_argument(recipePath + ": " + e.what());
    }
    return args;
}

std::vector<std::string> twoWayArguments(const sinterbed::app::RunRecipe& run)
{
    if (!run.twoWay) return {};
    std::vector<std::string> args{"--coupling", "two-way"};
    if (run.demTimePerExchange)
        args.insert(args.end(), {"--dem-time-per-exchange", fmt::format("{}", *run.demTimePerExchange)});
    if (run.maxExchanges) args.insert(args.end(), {"--max-exchanges", std::to_string(*run.maxExchanges)});
    return args;
}

// A run recipe's inputs in run.json, for the report.
void recordRunInputs(const sinterbed::app::RunRecipe& run, const sinterbed::app::PreparedGranules& granules,
                     nlohmann::json& j)
{
    j["coupling"] = run.twoWay ? "two-way" : "one-way";
    j["blend"] = run.blend;
    j["material"] = run.material;
    j["cut_m"] = run.cutSize;
    j["coarse_graining"] = run.coarseGraining;
    j["within_class"] = run.withinClass;
    j["seed"] = run.seed;
    j["pot_diameter_m"] = run.potDiameter;
    j["fill_height_m"] = run.bedHeight;
    j["young_modulus_pa"] = run.youngModulus ? nlohmann::json(*run.youngModulus) : nlohmann::json();
    j["force_fraction"] = run.forceFraction ? nlohmann::json(*run.forceFraction) : nlohmann::json();
    j["sphericity"] = run.sphericity.value_or(1.0);
    j["laws"] = sinterbed::app::runLaws(run, granules);
    j["setup"] = sinterbed::app::runSetup(run);
    j["inputs"] = sinterbed::app::blendInputs(granules);
}

// Stage 0 of a run recipe: its blend and material become OUT/pack_recipe.toml, and its [flow]
// the flow stage's drive (unless the command line gives one), mesh and drag.
void granulate(const RunOptions& o, const fs::path& out, std::optional<std::uint64_t> seed, RunPlan& plan)
{
    auto run = sinterbed::app::loadRunRecipe(o.recipe);  // validates, names bad fields
    if (seed) run.seed = *seed;
    plan.dragArgs = dragArguments(run, o.recipe);
    const auto granules = sinterbed::app::prepareGranules(run);
    plan.packRecipe = (out / "pack_recipe.toml").string();
    std::ofstream(plan.packRecipe) << sinterbed::app::packRecipeToml(run, granules);
    fmt::print("[0/3] granulation: blend {}, material {}{}: Sauter mean {:.3f} mm (blend) -> {:.3f} mm packed; "
               "DEM recipe {}\n",
               run.blend, granules.material.name,
               run.cutSize > 0 ? fmt::format(", cut at {:g} mm", run.cutSize * 1e3) : std::string(),
               granules.sauterFull * 1e3, granules.sauterUsed * 1e3, plan.packRecipe);
    if (!o.suction && !(o.velocity > 0)) {
        plan.suction = run.suction;
        plan.velocity = run.suction ? 0 : run.velocity;
    }
    plan.cellSize = run.cellSize;
    plan.suctionPa = run.suctionPa;
    plan.twoWayArgs = twoWayArguments(run);
    recordRunInputs(run, granules, plan.runJson);
}

// The pack recipe, validated; one for LAMMPS is refused before the pack, in the run recipe's
// own terms as well as the pack recipe's.
sinterbed::dem::Recipe checkedPackRecipe(const RunOptions& o, const std::string& packRecipe)
{
    auto recipe = sinterbed::dem::loadRecipe(packRecipe);  // validates, names bad fields
    if (recipe.engine.kind != "lammps") return recipe;
    try {
        sinterbed::dem::lammps::requireLammpsSupport(recipe);
    } catch (const sinterbed::dem::RecipeError& e) {
        throw std::invalid_argument(fmt::format(
            "{}: dem.engine = \"lammps\" runs only the laws both engines have (in a run recipe: dem.normal_law = "
            "\"hertz\", dem.adhesion = \"none\", dem.rolling_friction = 0, dem.embed_fines = false, no moisture "
            "bridges); {}",
            o.recipe, e.what()));
    }
    return recipe;
}

// Stage 1 packing into OUT/bed; returns the bed file and the whole pack's wall seconds.
std::pair<std::string, double> packBed(const RunOptions& o, const fs::path& out, const std::string& self,
                                       const std::string& packRecipe)
{
    const auto t0 = std::chrono::steady_clock::now();
    const fs::path bedDir = out / "bed";
    fmt::print("[1/3] packing {} -> {}\n", packRecipe, bedDir.string());
    // --resume: a pack that was interrupted or killed in this folder continues from its
    // checkpoint (same recipe only), so rerunning the same command loses nothing; a damaged
    // checkpoint or one of another recipe stops the pack unless --fresh says to discard it.
    std::vector<std::string> argv{self, "pack", packRecipe, "-o", bedDir.string(), o.fresh ? "--fresh" : "--resume"};
    if (o.threads > 0) argv.insert(argv.end(), {"--threads", std::to_string(o.threads)});
    runStage(argv, "packing", out);
    const std::string bed = (bedDir / "bed.h5").string();
    return {bed, packWallTime(bed, seconds(t0))};
}

// Stage 1 with --bed-file: the given bed copied into OUT/bed (with its checkpoint for two-way
// coupling, which restarts the DEM from it); returns the copy.
std::string reuseBed(const RunOptions& o, const fs::path& out, bool twoWay)
{
    const fs::path bedDir = out / "bed";
    // A pack's checkpoint beside a bed copied from elsewhere would be taken for that bed's. One
    // that an earlier call copied with the same bed (a two-way rerun) is that bed's own.
    const fs::path source = bedDir / "copied_from.txt";
    std::string copiedFrom;
    if (std::ifstream in{source}) std::getline(in, copiedFrom);
    if (fs::exists(bedDir / "checkpoint.h5") && copiedFrom != fs::absolute(o.bed).string()) {
        if (!o.fresh)
            throw std::runtime_error(fmt::format(
                "{} holds a pack's checkpoint; --bed-file {} would put another bed beside it. Choose another "
                "output folder, or add --fresh to discard that pack",
                bedDir.string(), o.bed));
        fs::remove_all(bedDir);
    }
    fs::create_directories(bedDir);
    fs::copy_file(o.bed, bedDir / "bed.h5", fs::copy_options::overwrite_existing);
    const fs::path ckpt = fs::path(o.bed).parent_path() / "checkpoint.h5";
    if (twoWay && fs::exists(ckpt)) {
        fs::copy_file(ckpt, bedDir / "checkpoint.h5", fs::copy_options::overwrite_existing);
        std::ofstream(source) << fs::absolute(o.bed).string() << "\n";
    }
    fmt::print("[1/3] reusing the packed bed {}\n", o.bed);
    return (bedDir / "bed.h5").string();
}

// Stage 2: the coupled flow through BED in OUT/case (two-way: after the rigid bed's in
// OUT/case-rigid); returns its wall seconds.
double flowStage(const RunOptions& o, const fs::path& out, const std::string& self, const RunPlan& plan,
                 const std::string& bed, double potDiameter)
{
    const auto t0 = std::chrono::steady_clock::now();
    std::vector<std::string> argv{self, "flow", "--bed-file", bed, "--diameter-mm",
                                  fmt::format("{}", potDiameter * 1e3), "--np", std::to_string(o.np)};
    if (plan.suction) argv.insert(argv.end(), {"--drive", "suction"});
    if (plan.suction && plan.suctionPa)
        argv.insert(argv.end(), {"--suction-mmH2O", fmt::format("{}", *plan.suctionPa / 9.80665)});
    else if (plan.velocity > 0) argv.insert(argv.end(), {"--velocity", fmt::format("{}", plan.velocity)});
    if (plan.cellSize) argv.insert(argv.end(), {"--cell-size-mm", fmt::format("{}", *plan.cellSize * 1e3)});
    argv.insert(argv.end(), plan.dragArgs.begin(), plan.dragArgs.end());
    for (auto& w : checkedFlowArgs(o.flowArgs)) argv.push_back(w);
    const auto& twoWayArgs = plan.twoWayArgs;
    if (!twoWayArgs.empty()) {
        // The bed as packed first: the compaction's "before".
        fmt::print("[2/3] flow through the rigid bed as packed in {}/case-rigid\n", out.string());
        std::vector<std::string> rigid = argv;
        rigid.insert(rigid.end(), {"-o", (out / "case-rigid").string()});
        runStage(rigid, "the rigid-bed flow stage", out);
        argv.insert(argv.end(), twoWayArgs.begin(), twoWayArgs.end());
    }
    fmt::print("[2/3] coupled flow{} in {}/case\n", twoWayArgs.empty() ? "" : " (two-way: the bed moves under the drag)",
               out.string());
    argv.insert(argv.end(), {"-o", (out / "case").string()});
    runStage(argv, "the flow stage", out);
    return seconds(t0);
}

// The suction drive without a given suction stands for the pot's set point: 1000 mm H2O over the
// pot's 535 mm, so a shorter bed gets the same gradient (the whole 1000 mm H2O over a 200 mm
// column would blow 2.7 times the pot's gradient through it and compact a soft bed as hard).
// run.json records the suction the flow ran with (its "setup" is the recipe's, which a
// calibration is matched by).
void applyPotGradient(RunPlan& plan, const std::string& bed)
{
    namespace pot = sinterbed::foamcase::potGrateTest;
    if (plan.suction && !plan.suctionPa) {
        const double height = sinterbed::dem::readBedFile(bed).report.bedHeight;
        plan.suctionPa = pot::suctionOver(height);
        fmt::print("[2/3] suction {:.1f} mm H2O: the pot's {:g} mm H2O over {:g} mm, at this bed's height {:.1f} mm\n",
                   *plan.suctionPa / 9.80665, pot::suction / 9.80665, pot::bedHeight * 1e3, height * 1e3);
    }
    plan.runJson["suction_pa"] = plan.suction ? nlohmann::json(*plan.suctionPa) : nlohmann::json();
}

// One complete run (granulation, pack, flow) into OUT, with the run recipe's seed replaced by
// SEED when given.
void runOne(const RunOptions& o, const fs::path& out, std::optional<std::uint64_t> seed)
{
    const sinterbed::app::OutputLock lock(out);
    RunPlan plan;
    plan.packRecipe = o.recipe;
    plan.velocity = o.velocity;
    plan.suction = o.suction;
    const auto t0 = std::chrono::steady_clock::now();
    plan.runJson["recipe"] = fs::absolute(o.recipe).string();
    if (sinterbed::app::isRunRecipe(o.recipe)) granulate(o, out, seed, plan);
    nlohmann::json& runJson = plan.runJson;
    runJson["code_version"] = SINTERBED_VERSION;
    const double granulateSeconds = seconds(t0);
    runJson["velocity_m_s"] = plan.suction ? 0.0 : plan.velocity;
    runJson["suction"] = plan.suction;
    const auto recipe = checkedPackRecipe(o, plan.packRecipe);
    runJson["pot_diameter_m"] = recipe.potDiameter;
    const std::string self = (sinterbed::app::toolDir() / "bin/sinterbed").string();

    std::string bed;
    double packSeconds = 0;
    if (o.bed.empty()) std::tie(bed, packSeconds) = packBed(o, out, self, plan.packRecipe);
    else bed = reuseBed(o, out, !plan.twoWayArgs.empty());
    applyPotGradient(plan, bed);
    const double flowSeconds = flowStage(o, out, self, plan, bed, recipe.potDiameter);

    writeJson(out / "run.json", runJson);
    writeJson(out / "timings.json",
              {{"granulation_seconds", granulateSeconds}, {"pack_seconds", packSeconds}, {"flow_seconds", flowSeconds}});
    fmt::print("stage times: pack {:.1f} s, flow {:.1f} s\n", packSeconds, flowSeconds);
}

}  // namespace

void addRunCommand(CLI::App& app)
{
    auto o = std::make_shared<RunOptions>();
    CLI::App* cmd = app.add_subcommand(
        "run", "granulate and pack a blend, run the coupled pot-grate flow, report dP, flow, JPU and plots");
    cmd->add_option("recipe", o->recipe,
                    "run recipe (TOML with [granulation]; see openfoam_case/recipes/) or a DEM pack recipe")
        ->check(CLI::ExistingFile)
        ->capture_default_str();
    cmd->add_option("-o,--output", o->out, "output folder")->capture_default_str();
    cmd->add_option("--bed-file", o->bed, "reuse this packed bed (HDF5) instead of packing")->check(CLI::ExistingFile);
    cmd->add_option("--threads", o->threads, "DEM threads (default: all cores)")->check(CLI::Range(0, 1024));
    cmd->add_option("--np", o->np, "MPI ranks for the flow solver")->check(CLI::Range(1, 1024));
    cmd->add_option("--seeds", o->seeds,
                    "independent packings of a run recipe (seeds recipe seed .. seed + N - 1, in OUT/seed-K); the "
                    "report gives their mean and spread")
        ->check(CLI::Range(1, 100));
    cmd->add_option("--velocity", o->velocity, "superficial air velocity, m/s (velocity drive)")
        ->check(CLI::Range(1e-4, 100.0));
    cmd->add_flag("--suction", o->suction,
                  "run at the pot's set point, 1000 mm H2O over 535 mm: the same gradient over this bed "
                  "(flow.suction_mm_h2o of the recipe overrides it); answer: flow and JPU");
    cmd->add_flag("--fresh", o->fresh,
                  "discard what an earlier run left in the output folder (a pack's checkpoint, damaged or from "
                  "another recipe) and pack afresh");
    cmd->add_option("--flow-args", o->flowArgs, "further options for `sinterbed flow`, separated by spaces");
    cmd->callback([o] {
        const fs::path out = fs::absolute(o->out);
        checkedFlowArgs(o->flowArgs);  // before any packing
        if (o->seeds > 1 && !o->bed.empty()) throw std::invalid_argument("--seeds and --bed-file: a given bed has one seed");
        if (o->seeds > 1 && !sinterbed::app::isRunRecipe(o->recipe))
            throw std::invalid_argument("--seeds needs a run recipe (with [granulation]); " + o->recipe +
                                        " is a DEM pack recipe, whose seed is its own [seed]");
        if (o->seeds == 1) {
            runOne(*o, out, std::nullopt);
        } else {
            const std::uint64_t first = sinterbed::app::loadRunRecipe(o->recipe).seed;
            // The seeds of this call, for the report: a seed-K left by an earlier call with more
            // seeds is not one of them.
            nlohmann::json folders = nlohmann::json::array();
            for (int k = 1; k <= o->seeds; ++k) folders.push_back(fmt::format("seed-{}", k));
            fs::create_directories(out);
            fs::remove(out / "seeds.json");
            for (int k = 1; k <= o->seeds; ++k) {
                fmt::print("== seed {} of {} (seed = {}) ==\n", k, o->seeds, first + k - 1);
                runOne(*o, out / fmt::format("seed-{}", k), first + static_cast<std::uint64_t>(k - 1));
            }
            writeJson(out / "seeds.json", {{"folders", folders}});
        }
        fmt::print("[3/3] report\n");
        runStage({(sinterbed::app::toolDir() / "bin/sinterbed").string(), "report", out.string()}, "the report", out);
        fmt::print("outputs in {}\n", out.string());
    });
}
