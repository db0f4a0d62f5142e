// `sinterbed calibrate RECIPE (--target-dp-pa X [--measured-bed-height-mm H] | --target-jpu J)
//  [--parameter young_modulus_pa|force_fraction]`:
// find the granule parameter that reproduces a measured pressure drop (or JPU), with the
// spread over seeds as its uncertainty. The search is validation/calibrate.py.
#include "case_options.hpp"
#include "commands.hpp"

#include <fmt/core.h>

#include <cstdio>
#include <cstdlib>
#include <memory>
#include <stdexcept>

void addCalibrateCommand(CLI::App& app)
{
    struct Options {
        std::string recipe = std::string(SINTERBED_SOURCE_DIR) + "/openfoam_case/recipes/base_case.toml";
        std::string out = "sinterbed-calibration", parameter = "young_modulus_pa";
        double dp = 0, jpu = 0, tolerance = 0.02, measuredHeightMm = 0;
        std::vector<double> range;
        int seeds = 2, maxEvaluations = 8, threads = 1;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("calibrate", "find the Young's modulus or force fraction that reproduces a measured dP or JPU");
    cmd->add_option("recipe", o->recipe, "run recipe of the blend")->check(CLI::ExistingFile)->capture_default_str();
    cmd->add_option("-o,--output", o->out, "output folder (every run, calibration.json)")->capture_default_str();
    auto* dp = cmd->add_option("--target-dp-pa", o->dp, "measured bed pressure drop at the recipe's velocity, Pa")
                   ->check(CLI::PositiveNumber);
    auto* jpu = cmd->add_option("--target-jpu", o->jpu, "measured permeability at 1000 mm H2O, JPU")->check(CLI::PositiveNumber);
    dp->excludes(jpu);
    // A pot test's drop, with the recipe's shorter column: the runs are compared per metre of bed.
    auto* height = cmd->add_option("--measured-bed-height-mm", o->measuredHeightMm,
                                   "bed height over which --target-dp-pa was measured, when it is not the recipe's "
                                   "(e.g. 535 for the pot); each run's drop is scaled to it")
                       ->check(CLI::Range(1.0, 10000.0))
                       ->needs(dp);
    cmd->add_option("--parameter", o->parameter, "young_modulus_pa or force_fraction")
        ->check(CLI::IsMember({"young_modulus_pa", "force_fraction"}))
        ->capture_default_str();
    cmd->add_option("--range", o->range, "LO HI of the search (default 1e5 1e6 Pa, or 0.02 0.5)")->expected(2);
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
        std::string c = fmt::format("/usr/bin/python3 '{}/validation/calibrate.py' '{}' --sinterbed '{}/bin/sinterbed' --out '{}' "
                                    "--parameter {} --seeds {} --tolerance {} --max-evaluations {} --threads {}",
                                    SINTERBED_SOURCE_DIR, o->recipe, buildDirOfThisProgram().string(), o->out, o->parameter,
                                    o->seeds, o->tolerance, o->maxEvaluations, o->threads);
        c += dp->count() ? fmt::format(" --target-dp-pa {}", o->dp) : fmt::format(" --target-jpu {}", o->jpu);
        if (height->count()) c += fmt::format(" --measured-bed-height-m {}", o->measuredHeightMm * 1e-3);
        if (o->range.size() == 2) c += fmt::format(" --range {} {}", o->range[0], o->range[1]);
        std::fflush(stdout);
        if (std::system(c.c_str()) != 0) throw std::runtime_error("calibration failed (see " + o->out + ")");
    });
}
