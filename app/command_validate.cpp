// `sinterbed validate [glass-beads | calibration | all] [--full] [-o DIR]`: the validation
// suite (validation/validate.py): glass-bead beds against measurement, the published model
// and the packed-bed correlations; the base-case calibration studies; report.md/.html + PNGs.
#include "app_paths.hpp"
#include "commands.hpp"
#include "python_stage.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <vector>

#include <memory>
#include <stdexcept>

void addValidateCommand(CLI::App& app)
{
    struct Options {
        std::string suite = "all", out = "sinterbed-validation", only, pour = "peer";
        bool full = false, noRecorded = false;
        int seeds = 0, threads = 1;
    };
    auto o = std::make_shared<Options>();
    CLI::App* cmd = app.add_subcommand("validate", "run the glass-bead validation suite and/or the base-case calibration studies");
    cmd->add_option("suite", o->suite, "glass-beads, calibration or all")
        ->check(CLI::IsMember({"glass-beads", "calibration", "all"}))
        ->capture_default_str();
    cmd->add_option("-o,--output", o->out, "output folder (report.md, report.html, plots, every case)")->capture_default_str();
    cmd->add_flag("--full", o->full, "the published geometry: 140 mm pot with 535 mm beds, 70 x 200 mm column (hours)");
    cmd->add_flag("--no-recorded", o->noRecorded,
                  "with --full: compute every run instead of reusing the results recorded in validation/recorded/full");
    cmd->add_option("--seeds", o->seeds, "random packings per bed or point (default: glass beads 1 reduced, 3 full; calibration 1 reduced, 2 full)")->check(CLI::Range(1, 100));
    cmd->add_option("--threads", o->threads, "DEM threads per pack")->check(CLI::Range(1, 256))->capture_default_str();
    cmd->add_option("--pour", o->pour,
                    "the bead beds' pour: peer (the peer protocol's intensity) or gentle (a quarter of it, the intensity "
                    "at which the flask beds reach their measured densities)")
        ->check(CLI::IsMember({"peer", "gentle"}))
        ->capture_default_str();
    cmd->add_option("--only", o->only,
                    "parts, comma-separated (validation/parts.json lists them). Runs already in the output folder "
                    "are reused")
        ->check([](const std::string& v) {
            const auto parts = sinterbed::app::validationParts();
            std::size_t b = 0;
            while (b <= v.size()) {
                const std::size_t e = std::min(v.find(',', b), v.size());
                const std::string p = v.substr(b, e - b);
                if (std::find(parts.begin(), parts.end(), p) == parts.end())
                    return fmt::format("unknown part '{}'; allowed: {}", p, fmt::join(parts, ", "));
                b = e + 1;
            }
            return std::string();
        });
    cmd->callback([o] {
        std::vector<std::string> args{o->suite, "--sinterbed", (sinterbed::app::toolDir() / "bin/sinterbed").string(),
                                      "--out", o->out, "--threads", std::to_string(o->threads)};
        if (o->full) args.emplace_back("--full");
        if (o->noRecorded) args.emplace_back("--no-recorded");
        if (o->seeds > 0) args.insert(args.end(), {"--seeds", std::to_string(o->seeds)});
        if (o->pour != "peer") args.insert(args.end(), {"--pour", o->pour});
        if (!o->only.empty()) args.insert(args.end(), {"--only", o->only});
        sinterbed::app::runPythonStage("validation.validate", args,
                                       "validation failed (see " + o->out + "/report.md)");
    });
}
