// `sinterbed calibrate RECIPE (--target-dp-pa X [--measured-bed-height-mm H] | --target-jpu J)
//  [--parameter young_modulus_pa|force_fraction|sphericity]`:
// find the granule parameter that reproduces a measured pressure drop (or JPU), with the
// spread over seeds as its uncertainty. The search is validation/calibrate.py.
#include "app_paths.hpp"
#include "commands.hpp"
#include "python_stage.hpp"

#include <fmt/core.h>

#include <memory>
#include <stdexcept>

void addCalibrateCommand(CLI::App& app)
{
    struct Options {
        std::string recipe = (sinterbed::app::dataDir() / "openfoam_case/recipes/base_case.toml").string();
        std::string out = "sinterbed-calibration", parameter = "young_modulus_pa";
        double dp = 0, jpu = 0, tolerance = 0.02, measuredHeightMm = 0;
        std::vector<double> range;
        int seeds = 2, maxEvaluations = 8, threads = 1;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("calibrate", "fit the Young's modulus, force fraction or sphericity to a measured dP or JPU; writes the calibration file of sinterbed predict");
    cmd->add_option("recipe", o->recipe, "run recipe of the blend")->check(CLI::ExistingFile)->capture_default_str();
    cmd->add_option("-o,--output", o->out, "output folder (every run, calibration.json)")->capture_default_str();
    auto* dp = cmd->add_option("--target-dp-pa", o->dp, "measured bed pressure drop at the recipe's velocity, Pa")
                   ->check(CLI::PositiveNumber);
    auto* jpu = cmd->add_option("--target-jpu", o->jpu, "measured permeability of the pot at 1000 mm H2O over its 535 mm, JPU (compared with each run's set point over 535 mm)")->check(CLI::PositiveNumber);
    dp->excludes(jpu);
    // A pot test's drop, with the recipe's shorter column: the runs are compared per metre of bed.
    auto* height = cmd->add_option("--measured-bed-height-mm", o->measuredHeightMm,
                                   "bed height over which --target-dp-pa was measured, when it is not the recipe's "
                                   "(e.g. 535 for the pot); each run's drop is scaled to it")
                       ->check(CLI::Range(1.0, 10000.0))
                       ->needs(dp);
    cmd->add_option("--parameter", o->parameter,
                    "young_modulus_pa, force_fraction (both repack every seed) or sphericity (the granules' shape "
                    "in the drag: one pack per seed, the flow rerun)")
        ->check(CLI::IsMember({"young_modulus_pa", "force_fraction", "sphericity"}))
        ->capture_default_str();
    cmd->add_option("--range", o->range, "LO HI of the search (default 1e5 1e6 Pa, 0.02 0.5, or 0.5 1 for sphericity)")->expected(2);
    cmd->add_option("--seeds", o->seeds, "random packings per evaluation")->check(CLI::Range(1, 100))->capture_default_str();
    cmd->add_option("--tolerance", o->tolerance, "relative tolerance on the mean answer")
        ->check(CLI::Range(1e-4, 0.5))
        ->capture_default_str();
    cmd->add_option("--max-evaluations", o->maxEvaluations, "parameter values tried at most")
        ->check(CLI::Range(2, 100))
        ->capture_default_str();
    cmd->add_option("--threads", o->threads, "DEM threads per pack")->check(CLI::Range(1, 1024))->capture_default_str();
    cmd->callback([o, dp, jpu, height] {
        if (dp->count() == 0 && jpu->count() == 0) throw std::invalid_argument("calibrate: give --target-dp-pa or --target-jpu");
        std::vector<std::string> args{o->recipe,
                                      "--sinterbed",
                                      (sinterbed::app::toolDir() / "bin/sinterbed").string(),
                                      "--out",
                                      o->out,
                                      "--parameter",
                                      o->parameter,
                                      "--seeds",
                                      std::to_string(o->seeds),
                                      "--tolerance",
                                      fmt::format("{}", o->tolerance),
                                      "--max-evaluations",
                                      std::to_string(o->maxEvaluations),
                                      "--threads",
                                      std::to_string(o->threads)};
        if (dp->count()) args.insert(args.end(), {"--target-dp-pa", fmt::format("{}", o->dp)});
        else args.insert(args.end(), {"--target-jpu", fmt::format("{}", o->jpu)});
        if (height->count()) args.insert(args.end(), {"--measured-bed-height-m", fmt::format("{}", o->measuredHeightMm * 1e-3)});
        if (o->range.size() == 2)
            args.insert(args.end(), {"--range", fmt::format("{}", o->range[0]), fmt::format("{}", o->range[1])});
        sinterbed::app::runPythonStage("validation.calibrate", args, "calibration failed (see " + o->out + ")");
    });
}
