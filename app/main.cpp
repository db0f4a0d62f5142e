// sinterbed: predicts the cold permeability of a sinter bed by coupled DEM-CFD.
// Pipeline: granulate -> pack -> case -> flow (-> report).
#include "commands.hpp"

#include <fmt/core.h>

#include <csignal>
#include <exception>

int main(int argc, char** argv)
{
    // Past a file-size limit a write fails with EFBIG, which the writers report naming the file;
    // the default action of SIGXFSZ would end the program before it could say so.
    std::signal(SIGXFSZ, SIG_IGN);
    CLI::App app{"sinterbed " SINTERBED_VERSION
                 ": coupled DEM-CFD prediction of sinter-bed permeability"};
    app.require_subcommand(1);
    app.set_version_flag("--version", std::string("sinterbed ") + SINTERBED_VERSION);
#ifdef SINTERBED_HAS_GRANULATE_COMMAND
    addGranulateCommand(app);
#endif
#ifdef SINTERBED_HAS_PACK_COMMAND
    addPackCommand(app);
#endif
#ifdef SINTERBED_HAS_ANALYSE_COMMAND
    addAnalyseCommand(app);
#endif
#ifdef SINTERBED_HAS_CASE_COMMAND
    addCaseCommand(app);
#endif
#ifdef SINTERBED_HAS_FLOW_COMMAND
    addFlowCommand(app);
#endif
#ifdef SINTERBED_HAS_RUN_COMMAND
    addRunCommand(app);
#endif
#ifdef SINTERBED_HAS_REPORT_COMMAND
    addReportCommand(app);
#endif
#ifdef SINTERBED_HAS_VALIDATE_COMMAND
    addValidateCommand(app);
#endif
#ifdef SINTERBED_HAS_CALIBRATE_COMMAND
    addCalibrateCommand(app);
#endif
#ifdef SINTERBED_HAS_PREDICT_COMMAND
    addPredictCommand(app);
#endif
#ifdef SINTERBED_HAS_REFERENCE_COMMAND
    addReferenceCommand(app);
#endif
    try {
        app.parse(argc, argv);
    } catch (const CLI::ParseError& e) {
        return app.exit(e);
    } catch (const std::exception& e) {
        fmt::print(stderr, "sinterbed: error: {}\n", e.what());
        return 1;
    }
    return 0;
}
