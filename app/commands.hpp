// Subcommands of the `sinterbed` program; each is defined in command_<name>.cpp.
#pragma once
#include <CLI/CLI.hpp>

void addGranulateCommand(CLI::App& app);
void addPackCommand(CLI::App& app);
void addAnalyseCommand(CLI::App& app);
void addCaseCommand(CLI::App& app);
void addFlowCommand(CLI::App& app);
void addRunCommand(CLI::App& app);
void addReportCommand(CLI::App& app);
void addValidateCommand(CLI::App& app);
void addCalibrateCommand(CLI::App& app);
void addPredictCommand(CLI::App& app);
void addReferenceCommand(CLI::App& app);
