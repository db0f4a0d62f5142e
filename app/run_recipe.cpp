#include "run_recipe.hpp"

#include "run_recipe_fields.hpp"
#include "sinterbed/config/message_text.hpp"
#include "sinterbed/dem/recipe_shape.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <fstream>
#include <map>
#include <sstream>

namespace sinterbed::app {

RunRecipe::RunRecipe()
{
    for (const RunRecipeTable* t : runRecipeTables()) t->applyDefaults(*this);
}

namespace {

constexpr double kMm = 1e-3;
constexpr double kPaPerMmH2O = 9.80665;

using config::numberText;
using Given = std::map<std::string, config::GivenKeys>;

bool given(const Given& g, const std::string& table, const char* key)
{
    const auto it = g.find(table);
    return it != g.end() && it->second.count(key) > 0;
}

// The rules between fields: a key that means something only beside another's value.
void checkCombinations(const RunRecipe& r, const Given& g)
{
    const std::string& src = r.source;
    if (given(g, "dem", "ranks") && r.engine != "lammps")
        demTable().refuse(src, "ranks", numberText(r.ranks), "only with engine = \"lammps\"");
    if (given(g, "flow", "velocity_m_s") && r.suction)
        flowTable().refuse(src, "velocity_m_s", numberText(r.velocity), "only with drive = \"velocity\"");
    if (given(g, "flow", "suction_mm_h2o") && !r.suction)
        flowTable().refuse(src, "suction_mm_h2o", numberText(*r.suctionPa / kPaPerMmH2O), "only with drive = \"suction\"");
    if (given(g, "flow", "ergun_preset") && r.drag != "Ergun")
        flowTable().refuse(src, "ergun_preset", config::quotedText(r.ergunPreset), "only with drag = \"Ergun\"");
    for (const char* key : {"max_exchanges", "dem_time_per_exchange_s"})
        if (given(g, "flow", key) && !r.twoWay) flowTable().refuse(src, key, "given", "only with coupling = \"two-way\"");
    if (r.freeboard <= r.dropHeight)
        throw RunRecipeError(fmt::format("{}: pot.freeboard_mm = {:g} must exceed dem.drop_height_mm = {:g} (the pour zone "
                                         "sits in the freeboard above the fill height)",
                                         src, r.freeboard / kMm, r.dropHeight / kMm));
}

// Shaped granules take no embedded fines (embed_fines then defaults to false), and the LAMMPS
// engine packs spheres: refused in the run recipe's own keys before any work.
void checkShape(const RunRecipe& r, const Given& g)
{
    if (r.shape.kind == dem::ShapeKind::Sphere) return;
    const std::string kind = config::quotedText(dem::shapeKindName(r.shape.kind));
    if (given(g, "dem", "embed_fines") && r.embedFines)
        demTable().refuse(r.source, "embed_fines", "true", "false with shape.kind = " + kind + " (embedding merges spheres only)");
    if (r.engine == "lammps")
        demTable().refuse(r.source, "engine", "\"lammps\"", "\"sinterbed\" with shape.kind = " + kind +
                                                               " (the LAMMPS engine packs spheres)");
    if (r.sphericity)
        flowTable().refuse(r.source, "sphericity", numberText(*r.sphericity),
                           "absent with shape.kind = " + kind + " (each cell takes its granules' own)");
}

toml::table parseToml(const std::string& tomlText, const std::string& source)
{
    try {
        return toml::parse(tomlText, source);
    } catch (const toml::parse_error& e) {
        throw RunRecipeError(fmt::format("{}: not valid TOML: {} (line {})", source, e.description(),
                                         e.source().begin.line));
    }
}

}  // namespace

RunRecipe parseRunRecipe(const std::string& tomlText, const std::string& source)
{
    const toml::table root = parseToml(tomlText, source);
    std::map<std::string, const RunRecipeTable*> tables;
    for (const RunRecipeTable* t : runRecipeTables()) tables[t->name()] = t;
    for (const auto& [k, node] : root) {
        const std::string key(k.str());
        if (!tables.count(key) && key != "shape")
            throw RunRecipeError(fmt::format("{}: unknown table [{}]: allowed [granulation], [pot], [dem], [flow], [shape]",
                                             source, config::messageText(key)));
        if (!node.is_table())
            throw RunRecipeError(fmt::format("{}: {} must be a table ([{}]), not a value", source, key, key));
    }
    if (!root["granulation"].as_table())
        throw RunRecipeError(fmt::format("{}: a run recipe needs a [granulation] table (blend, material)", source));

    RunRecipe r;
    r.source = source;
    Given g;
    try {
        for (const RunRecipeTable* t : runRecipeTables()) g[t->name()] = t->read(root[t->name()].as_table(), r, source);
        checkCombinations(r, g);
        r.shape = dem::readShapeTable(root["shape"].as_table(), "shape");
    } catch (const config::ConfigError& e) {
        throw RunRecipeError(e.what());
    } catch (const dem::RecipeError& e) {
        throw RunRecipeError(fmt::format("{}: {}", source, e.what()));
    }
    checkShape(r, g);
    return r;
}

RunRecipe loadRunRecipe(const std::filesystem::path& path)
{
    std::ifstream in(path);
    if (!in) throw RunRecipeError(fmt::format("cannot read run recipe {}", path.string()));
    std::stringstream ss;
    ss << in.rdbuf();
    return parseRunRecipe(ss.str(), path.string());
}

bool isRunRecipe(const std::filesystem::path& path)
{
    try {
        // Without [granulation], a file with neither of a pack recipe's required [[materials]] and
        // [[interactions]] is a run recipe too (an empty one, a misspelt [granulaton]): its errors
        // then name the run recipe's tables, not "materials is missing".
        const toml::table root = toml::parse_file(path.string());
        return root["granulation"].is_table() || (!root.contains("materials") && !root.contains("interactions"));
    } catch (const toml::parse_error&) {
        return false;  // the pack-recipe parser reports the syntax error
    }
}

}  // namespace sinterbed::app
