// `sinterbed report OUTDIR`: the report of a `sinterbed run` folder: summary.json,
// report.md (with the published numbers beside ours for the study's base case) and
// the PNG plots, printed as a table. The work is done by validation/plots/run_report.py.
#include "commands.hpp"
#include "python_stage.hpp"

#include <fmt/core.h>

#include <filesystem>
#include <memory>
#include <stdexcept>

void addReportCommand(CLI::App& app)
{
    auto dir = std::make_shared<std::string>();
    CLI::App* cmd = app.add_subcommand("report", "summary, report.md and plots of a `sinterbed run` output folder");
    cmd->add_option("OUTDIR", *dir, "output folder of `sinterbed run`")->required()->check(CLI::ExistingDirectory);
    cmd->callback([dir] {
        namespace fs = std::filesystem;
        // A single run, or a folder of seed-K runs (`run --seeds N`).
        const fs::path first = fs::exists(fs::path(*dir) / "seed-1") ? fs::path(*dir) / "seed-1" : fs::path(*dir);
        for (const char* need : {"bed/bed.h5", "case/postProcessing/potGrate/summary.json"})
            if (!fs::exists(first / need))
                throw std::runtime_error(
                    fmt::format("{}: no {} (is it the output folder of `sinterbed run`?)", first.string(), need));
        sinterbed::app::runPythonStage("validation.plots.run_report", {*dir}, "the report failed");
    });
}
