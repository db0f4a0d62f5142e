// `sinterbed predict --calibration CAL --blend B --material M [--blend B2 --material M2 ...] -o OUT`:
// the pot-grate answer for new blends from a calibration made on a reference blend. Each blend is
// run (pack, coupled flow) in the calibration's setup with its own measured inputs (sieve table,
// material) and the calibrated parameters, over several seeds; the flow is repeated at several
// velocities on each packed bed. Out come, at the 1000 mm H2O set point over the pot's 535 mm, the
// air velocity, the flow and the JPU with their spread over seeds, the dP(U) curve and its
// exponent, and one comparison table and plot. Every input is checked before any packing: a
// calibration of other laws, another setup or an incompatible version is refused, naming what
// differs. The runs and the table are validation/predict.py.
#include "app_paths.hpp"
#include "calibration_file.hpp"
#include "commands.hpp"
#include "python_stage.hpp"
#include "run_inputs.hpp"
#include "run_recipe.hpp"

#include <fmt/format.h>

#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <tuple>
#include <set>
#include <stdexcept>

namespace {

namespace fs = std::filesystem;

// A blend or material argument as the recipe written into OUT must name it: a file as an
// absolute path (the recipe lives elsewhere), a name in the data folder as it is.
std::string asRecipeValue(const std::string& arg)
{
    std::error_code ec;
    if (fs::is_regular_file(arg, ec)) return fs::absolute(arg).string();
    if (arg.find('/') != std::string::npos || arg.find(".toml") != std::string::npos)
        throw std::invalid_argument(fmt::format("predict: no such file {}", arg));
    return arg;
}

// A folder name for the blend: its file's stem, kept to letters, digits, '-', '_' and '.'.
std::string label(const std::string& blend, std::set<std::string>& used)
{
    std::string s = fs::path(blend).stem().string();
    for (char& ch : s)
        if (!std::isalnum(static_cast<unsigned char>(ch)) && ch != '-' && ch != '_' && ch != '.') ch = '_';
    if (s.empty() || s[0] == '.') s = "blend" + s;
    std::string name = s;
    for (int k = 2; used.count(name); ++k) name = fmt::format("{}-{}", s, k);
    used.insert(name);
    return name;
}

struct PredictOptions {
    std::string calibration, out = "sinterbed-prediction";
    std::vector<std::string> blends, materials;
    std::vector<double> velocities{0.3, 0.5, 0.68, 0.9, 1.2};
    int seeds = 3, threads = 0;
    double potDiameterMm = 140.0;  // the pot-grate study's pot
};

// The blend's run recipe in the calibration's setup, refused unless it parses, its granules can
// be prepared and its laws and setup are the calibration's. WHAT names it in the messages.
std::string checkedBlendRecipe(const PredictOptions& o, const sinterbed::app::Calibration& cal, std::size_t k,
                               const std::string& what)
{
    const std::string text =
        sinterbed::app::predictionRecipe(cal, asRecipeValue(o.blends[k]), asRecipeValue(o.materials[k]));
    std::optional<sinterbed::app::RunRecipe> parsed;
    std::optional<sinterbed::app::PreparedGranules> prepared;
    try {
        parsed = sinterbed::app::parseRunRecipe(text, what);
        prepared = sinterbed::app::prepareGranules(*parsed);
    } catch (const std::exception& e) {
        throw std::invalid_argument(fmt::format("predict: {}", e.what()));
    }
    const auto& run = *parsed;
    const auto& granules = *prepared;
    for (const auto& [kind, mine, theirs] :
         {std::tuple{"laws", sinterbed::app::runLaws(run, granules), cal.laws},
          std::tuple{"setup", sinterbed::app::runSetup(run), cal.setup}}) {
        const std::string diff = sinterbed::app::firstMismatch(theirs, mine);
        if (!diff.empty())
            throw std::invalid_argument(fmt::format(
                "predict: {}: the {} differ from the calibration's ({}): {}; calibrate a reference blend "
                "with this material model first",
                what, kind, o.calibration, diff));
    }
    return text;
}

// Checks every input, writes each blend's recipe to OUT/blends/NAME/recipe.toml, then runs
// the prediction on them all.
void runPredict(const PredictOptions& o)
{
    if (o.materials.size() != o.blends.size())
        throw std::invalid_argument(fmt::format(
            "predict: {} --blend and {} --material given: each blend needs its own material (its density, "
            "friction and moisture are measured per blend), one --material after each --blend",
            o.blends.size(), o.materials.size()));
    const auto cal = sinterbed::app::loadCalibration(o.calibration);
    if (!sinterbed::app::sameCodeSeries(cal.codeVersion, SINTERBED_VERSION))
        throw std::invalid_argument(fmt::format(
            "predict: {} was made by sinterbed {}; this is sinterbed {}, whose laws may differ: calibrate again",
            o.calibration, cal.codeVersion, SINTERBED_VERSION));
    const fs::path out = fs::absolute(o.out);
    std::vector<std::string> args{"--sinterbed", (sinterbed::app::toolDir() / "bin/sinterbed").string(), "--out",
                                  out.string(), "--calibration", fs::absolute(o.calibration).string(),
                                  "--seeds", std::to_string(o.seeds), "--threads", std::to_string(o.threads),
                                  "--pot-diameter-m", fmt::format("{}", 1e-3 * o.potDiameterMm), "--velocities"};
    for (double u : o.velocities) args.push_back(fmt::format("{}", u));
    // Every blend is checked before the first is packed.
    std::set<std::string> used;
    std::vector<std::pair<std::string, std::string>> recipes;
    for (std::size_t k = 0; k < o.blends.size(); ++k) {
        const std::string name = label(o.blends[k], used);
        const std::string what = fmt::format("--blend {} --material {}", o.blends[k], o.materials[k]);
        const std::string text = checkedBlendRecipe(o, cal, k, what);
        const fs::path recipe = out / "blends" / name / "recipe.toml";
        recipes.emplace_back(name, recipe.string());
        fs::create_directories(recipe.parent_path());
        std::ofstream(recipe) << text;
    }
    for (const auto& [name, recipe] : recipes) args.insert(args.end(), {"--blend", name, recipe});
    sinterbed::app::runPythonStage("validation.predict", args, "prediction failed (see " + out.string() + ")");
}

}  // namespace

void addPredictCommand(CLI::App& app)
{
    auto o = std::make_shared<PredictOptions>();
    CLI::App* cmd = app.add_subcommand(
        "predict", "predict the set-point velocity, flow and JPU of new blends from a calibration file");
    cmd->add_option("-c,--calibration", o->calibration, "calibration file (calibration.json of sinterbed calibrate)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--blend", o->blends, "blend sieve table (file or name in granulation/blends); repeat for several")
        ->required();
    cmd->add_option("--material", o->materials,
                    "granule material of the blend before it (file or name in granulation/materials): density, "
                    "friction, moisture; one per --blend, in the same order")
        ->required();
    cmd->add_option("-o,--output", o->out, "output folder (prediction.md, prediction.json, prediction.png, runs)")
        ->capture_default_str();
    cmd->add_option("--seeds", o->seeds, "packings per blend (the spread is over them)")
        ->check(CLI::Range(3, 100))
        ->capture_default_str();
    cmd->add_option("--velocities", o->velocities, "superficial velocities of the dP(U) curve, m/s")
        ->check(CLI::Range(0.01, 20.0))
        ->expected(3, 20);
    cmd->add_option("--threads", o->threads, "DEM threads per pack (default: all cores)")->check(CLI::Range(0, 1024));
    cmd->add_option("--pot-diameter-mm", o->potDiameterMm,
                    "the pot the air flow is given for, mm (the velocity and the JPU do not depend on it)")
        ->check(CLI::Range(10.0, 5000.0))
        ->capture_default_str();
    cmd->callback([o] { runPredict(*o); });
}
