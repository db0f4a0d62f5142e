#include "python_stage.hpp"

#include "app_paths.hpp"
#include "child_process.hpp"

#include <nlohmann/json.hpp>

#include <cstdlib>
#include <fstream>
#include <stdexcept>

namespace sinterbed::app {

void runPythonStage(const std::string& module, const std::vector<std::string>& args, const std::string& failure)
{
    std::vector<std::string> argv{python(), "-m", module};
    argv.insert(argv.end(), args.begin(), args.end());
    ChildOptions options;
    std::string path = dataDir().string();
    if (const char* own = std::getenv("PYTHONPATH"); own != nullptr && *own != '\0') path += ":" + std::string(own);
    options.environment = {{"PYTHONPATH", path}};
    const ChildResult r = runChild(argv, options);
    if (r.stopSignal != 0) std::exit(128 + r.stopSignal);
    if (!r.ok()) throw std::runtime_error(failure + " (" + displayCommand(argv) + ")");
}

std::vector<std::string> validationParts()
{
    const auto file = dataDir() / "validation/parts.json";
    std::ifstream in(file);
    if (!in) throw std::runtime_error(file.string() + ": missing (the validation suite's list of parts)");
    std::vector<std::string> parts;
    try {
        const auto j = nlohmann::ordered_json::parse(in);  // the suites in the file's order
        for (const auto& [suite, names] : j.items())
            for (const auto& n : names) parts.push_back(n.get<std::string>());
    } catch (const nlohmann::json::exception& e) {
        throw std::runtime_error(file.string() + ": " + e.what());
    }
    return parts;
}

}  // namespace sinterbed::app
