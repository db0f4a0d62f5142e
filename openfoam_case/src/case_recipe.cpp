// Reads a pot-grate case recipe (TOML) through the tables of case_fields.cpp: every key, its
// type, unit and range as declared there; lengths in mm and the suction in mm H2O become SI.
#include "sinterbed/foamcase/case_fields.hpp"
#include "sinterbed/config/message_text.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <filesystem>

namespace sinterbed::foamcase {

namespace {

using config::ConfigError;
using config::messageText;

toml::table parseRecipe(const std::filesystem::path& file)
{
    try {
        return toml::parse_file(file.string());
    } catch (const toml::parse_error& e) {
        throw ConfigError(fmt::format("{}: not valid TOML: {} (line {})", messageText(file.string()), e.description(),
                                      e.source().begin.line));
    }
}

// Only the five tables, each a table; a key an older recipe wrote names its new name.
void checkTables(const toml::table& root, const std::string& source)
{
    for (const auto& [k, node] : root) {
        const std::string key(k.str());
        if (key != "pot" && key != "mesh" && key != "flow" && key != "bed" && key != "solver")
            throw ConfigError(fmt::format("{}: unknown table [{}]: allowed [pot], [mesh], [flow], [bed], [solver]",
                                          source, messageText(key)));
        if (!node.is_table())
            throw ConfigError(fmt::format("{}: {} must be a table ([{}]), not a value", source, key, key));
    }
    for (const RenamedKey& r : caseRecipeRenamedKeys())
        if (const toml::table* t = root[r.table].as_table(); t && t->contains(r.old))
            throw ConfigError(fmt::format("{}: {}.{} was renamed {}", source, r.table, r.old, r.now));
}

// A file named in a recipe is relative to the recipe's folder (the case gets a copy).
std::string besideRecipe(const std::filesystem::path& file, const std::string& name)
{
    if (name.empty() || std::filesystem::path(name).is_absolute()) return name;
    return (std::filesystem::absolute(file).parent_path() / name).lexically_normal().string();
}

}  // namespace

CaseSpec loadCaseRecipe(const std::filesystem::path& file)
{
    const std::string source = messageText(file.string());
    const toml::table root = parseRecipe(file);
    checkTables(root, source);
    CaseSpec c;
    potTable().read(root["pot"].as_table(), c.pot, source);
    meshTable().read(root["mesh"].as_table(), c.mesh, source);
    flowTable().read(root["flow"].as_table(), c.flow, source);
    bedTable().read(root["bed"].as_table(), c.bed, source);
    solverTable().read(root["solver"].as_table(), c.solver, source);
    c.bed.bedFile = besideRecipe(file, c.bed.bedFile);
    c.bed.checkpointFile = besideRecipe(file, c.bed.checkpointFile);
    validate(c, source);
    return c;
}

}  // namespace sinterbed::foamcase
