// `sinterbed validate [glass-beads | calibration | all] [--full] [-o DIR]`: the validation
// suite (validation/validate.py): glass-bead beds against measurement, the published model
// and the packed-bed correlations; the base-case calibration studies; report.md/.html + PNGs.
#include "case_options.hpp"
#include "commands.hpp"

#include <fmt/core.h>

#include <algorithm>
#include <string>
#include <vector>

#include <cstdio>
#include <cstdlib>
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
                    "parts, comma-separated: 3mm,6mm,75/25,50/50,25/75,flask,pour (glass beads); young,force-fraction,psd,"
                    "recovery (calibration). Runs already in the output folder are reused")
        // Checked here too (validate.py has the same list, PARTS): the value goes into a shell command.
        ->check([](const std::string& v) {
            static const std::vector<std::string> parts{"3mm",   "6mm",   "75/25",          "50/50", "25/75",
                                                        "flask", "pour",  "young",          "force-fraction",
                                                        "psd",   "recovery"};
            std::size_t b = 0;
            while (b <= v.size()) {
                const std::size_t e = std::min(v.find(',', b), v.size());
                const std::string p = v.substr(b, e - b);
                if (std::find(parts.begin(), parts.end(), p) == parts.end())
                    return fmt::format("unknown part '{}'; allowed: 3mm, 6mm, 75/25, 50/50, 25/75, flask, pour, young, "
                                       "force-fraction, psd, recovery", p);
                b = e + 1;
            }
            return std::string();
        });
    cmd->callback([o] {
        std::string c = fmt::format("/usr/bin/python3 '{}/validation/validate.py' {} --sinterbed '{}/bin/sinterbed' --out '{}' "
                                    "--threads {}",
                                    SINTERBED_SOURCE_DIR, o->suite, (buildDirOfThisProgram()).string(), o->out, o->threads);
        if (o->full) c += " --full";
        if (o->noRecorded) c += " --no-recorded";
        if (o->seeds > 0) c += fmt::format(" --seeds {}", o->seeds);
        if (o->pour != "peer") c += fmt::format(" --pour {}", o->pour);
        if (!o->only.empty()) c += fmt::format(" --only '{}'", o->only);
        std::fflush(stdout);
        if (std::system(c.c_str()) != 0) throw std::runtime_error("validation failed (see " + o->out + "/report.md)");
    });
}
