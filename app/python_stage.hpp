// The parts of sinterbed written in Python (the run report, the validation suite, the
// calibration search), started from an argument vector with the Python that has their packages.
#pragma once

#include <string>
#include <vector>

namespace sinterbed::app {

/// Runs MODULE of the validation package (e.g. "validation.calibrate") with ARGS under python(),
/// as `python -m MODULE`, with dataDir() first on its PYTHONPATH; throws std::runtime_error with
/// FAILURE (and the command, for a rerun by hand) when it does not exit 0. A stop signal ends this
/// process.
void runPythonStage(const std::string& module, const std::vector<std::string>& args, const std::string& failure);

/// The validation suite's parts, in its order: validation/parts.json, the one list that the
/// suite and this front end both read.
std::vector<std::string> validationParts();

}  // namespace sinterbed::app
