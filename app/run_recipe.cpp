#include "run_recipe.hpp"

#include "sinterbed/config/message_text.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <vector>

namespace sinterbed::app {
namespace gran = sinterbed::granulation;

namespace {

constexpr double kMm = 1e-3;
constexpr double kPaPerMmH2O = 9.80665;

// One table of the recipe; every key read is ticked off so that typos are errors.
class Table {
public:
    Table(const toml::table* t, std::string name, const std::string& source)
        : t_(t), name_(std::move(name)), source_(source) {}

    [[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& allowed) const
    {
        throw RunRecipeError(fmt::format("{}: {}.{} = {}: allowed {}", source_, name_, config::messageText(key), value,
                                         allowed));
    }
    // A string value as the file has it, quoted.
    static std::string quoted(const std::string& v) { return "\"" + config::messageText(v) + "\""; }
    bool has(const std::string& key) const { return t_ && t_->contains(key); }

    std::optional<double> number(const std::string& key, double lo, double hi, const std::string& unit)
    {
        if (!has(key)) return std::nullopt;
        used_.push_back(key);
        const toml::node& n = *t_->get(key);
        std::optional<double> v = n.value<double>();
        if (!v || !(n.is_number())) fail(key, describe(n), "a number");
        if (!std::isfinite(*v) || *v < lo || *v > hi) fail(key, fmt::format("{:g}", *v), fmt::format("{:g} .. {:g} {}", lo, hi, unit));
        return v;
    }
    std::optional<bool> boolean(const std::string& key)
    {
        if (!has(key)) return std::nullopt;
        used_.push_back(key);
        const auto v = t_->get(key)->value<bool>();
        if (!v || !t_->get(key)->is_boolean()) fail(key, describe(*t_->get(key)), "true or false");
        return v;
    }
    std::optional<std::string> text(const std::string& key)
    {
        if (!has(key)) return std::nullopt;
        used_.push_back(key);
        const auto v = t_->get(key)->value<std::string>();
        if (!v || v->empty()) fail(key, describe(*t_->get(key)), "a non-empty string");
        return v;
    }
    void finish() const
    {
        if (!t_) return;
        for (const auto& [k, _] : *t_) {
            const std::string key(k.str());
            if (std::find(used_.begin(), used_.end(), key) == used_.end())
                throw RunRecipeError(fmt::format("{}: unknown key {}.{}", source_, name_, config::messageText(key)));
        }
    }

private:
    static std::string describe(const toml::node& n)
    {
        std::ostringstream os;
        n.visit([&](const auto& v) { os << v; });
        return config::messageText(os.str());
    }
    const toml::table* t_;
    std::string name_;
    const std::string& source_;
    std::vector<std::string> used_;
};


// [granulation]: the blend, the material and how the sizes are prepared.
void readGranulation(const toml::table* t, RunRecipe& r)
{
    Table g(t, "granulation", r.source);
    if (auto v = g.text("blend")) r.blend = *v;
    if (auto v = g.text("material")) r.material = *v;
    if (auto v = g.number("cut_mm", 0.0, 1e3, "mm (0 = the full distribution)")) r.cutSize = *v * kMm;
    if (auto v = g.number("coarse_graining", 1.0, 100.0, "(alpha >= 1)")) r.coarseGraining = *v;
    if (auto v = g.text("within_class")) {
        if (*v != "number-log-uniform" && *v != "mass-log-uniform")
            g.fail("within_class", Table::quoted(*v), "\"number-log-uniform\" (default), \"mass-log-uniform\"");
        r.withinClass = *v;
    }
    if (auto v = g.number("seed", 0.0, 9.0e15, "(a whole number)")) {
        if (*v != std::floor(*v)) g.fail("seed", fmt::format("{:g}", *v), "a whole number");
        r.seed = static_cast<std::uint64_t>(*v);
    }
    g.finish();
}

// [pot]: the column.
void readPot(const toml::table* t, RunRecipe& r)
{
    Table p(t, "pot", r.source);
    if (auto v = p.number("diameter_mm", 1.0, 5000.0, "mm")) r.potDiameter = *v * kMm;
    if (auto v = p.number("bed_height_mm", 1.0, 5000.0, "mm")) r.bedHeight = *v * kMm;
    if (auto v = p.number("freeboard_mm", 1.0, 5000.0, "mm")) r.freeboard = *v * kMm;
    p.finish();
}

// [dem]: the engine, the contact laws and the pour.
void readDem(const toml::table* t, RunRecipe& r)
{
    Table d(t, "dem", r.source);
    if (auto v = d.text("normal_law")) {
        if (*v != "linear-size" && *v != "linear-hysteretic" && *v != "linear" && *v != "hertz")
            d.fail("normal_law", Table::quoted(*v),
                   "\"linear-size\" (default, stiffness E d as Rocky), \"linear-hysteretic\" (the same spring, "
                   "elastic-plastic: unloading stiffness K/e^2), \"linear\", \"hertz\"");
        r.normalLaw = *v;
    }
    if (auto v = d.text("engine")) {
        if (*v != "sinterbed" && *v != "lammps")
            d.fail("engine", Table::quoted(*v), "\"sinterbed\" (default), \"lammps\" (a LAMMPS deck on dem.ranks MPI ranks)");
        r.engine = *v;
    }
    if (auto v = d.number("ranks", 1.0, 4096.0, "(MPI ranks, a whole number)")) {
        if (*v != std::floor(*v)) d.fail("ranks", fmt::format("{:g}", *v), "a whole number");
        if (r.engine != "lammps") d.fail("ranks", fmt::format("{:g}", *v), "only with engine = \"lammps\"");
        r.ranks = static_cast<int>(*v);
    }
    if (auto v = d.text("adhesion")) {
        if (*v != "capillary" && *v != "force-fraction" && *v != "none")
            d.fail("adhesion", Table::quoted(*v),
                   "\"capillary\" (water bridges from the material's moisture), \"force-fraction\" (the pot-grate "
                   "study's F = f m g), \"none\"; without the key, the material's own law");
        r.adhesion = *v;
    }
    r.youngModulus = d.number("young_modulus_pa", 1e3, 1e13, "Pa");
    r.forceFraction = d.number("force_fraction", 0.0, 100.0, "(adhesion force / weight of the smaller particle)");
    if (auto v = d.number("adhesion_range_mm", 0.0, 100.0, "mm")) r.adhesionRange = *v * kMm;
    r.wallFriction = d.number("wall_friction", 0.0, 10.0, "(Coulomb coefficient)");
    r.rollingFriction = d.number("rolling_friction", 0.0, 10.0, "(rolling resistance coefficient; 0 = none)");
    if (auto v = d.number("pour_rate_kg_s", 1e-6, 1e3, "kg/s")) r.pourRate = *v;
    if (auto v = d.number("drop_height_mm", 1.0, 5000.0, "mm")) r.dropHeight = *v * kMm;
    if (auto v = d.number("settle_time_s", 0.0, 100.0, "s")) r.settleTime = *v;
    if (auto v = d.number("settle_fast_mass_fraction", 0.0, 0.01, "(share of the bed's mass)"))
        r.settleFastMassFraction = *v;
    if (auto v = d.boolean("embed_fines")) r.embedFines = *v;
    if (auto v = d.number("snapshot_interval_s", 0.0, 100.0, "s (0 = no pour snapshots)")) r.snapshotInterval = *v;
    d.finish();
}

// [flow]: the drive, the drag and the coupling.
void readFlow(const toml::table* t, RunRecipe& r)
{
    Table f(t, "flow", r.source);
    if (auto v = f.text("drive")) {
        if (*v != "velocity" && *v != "suction") f.fail("drive", Table::quoted(*v), "\"velocity\", \"suction\" (1000 mm H2O)");
        r.suction = *v == "suction";
    }
    if (auto v = f.number("velocity_m_s", 1e-6, 100.0, "m/s")) {
        if (r.suction) f.fail("velocity_m_s", fmt::format("{:g}", *v), "only with drive = \"velocity\"");
        r.velocity = *v;
    }
    if (auto v = f.number("suction_mm_h2o", 1.0, 1e5, "mm H2O (suction drive)")) {
        if (!r.suction) f.fail("suction_mm_h2o", fmt::format("{:g}", *v), "only with drive = \"suction\"");
        r.suctionPa = *v * kPaPerMmH2O;
    }
    if (auto v = f.number("cell_size_mm", 0.1, 1000.0, "mm")) r.cellSize = *v * kMm;
    // The names are checked where the case is written (sinterbed flow --drag), which knows the laws.
    if (auto v = f.text("drag")) r.drag = *v;
    if (auto v = f.text("ergun_preset")) {
        if (r.drag != "Ergun") f.fail("ergun_preset", Table::quoted(*v), "only with drag = \"Ergun\"");
        r.ergunPreset = *v;
    }
    r.sphericity = f.number("sphericity", 0.05, 1.0, "(surface of the equal-volume sphere / granule surface)");
    if (auto v = f.text("coupling")) {
        if (*v != "one-way" && *v != "two-way")
            f.fail("coupling", Table::quoted(*v), "\"one-way\" (default: the bed as packed, rigid), \"two-way\" (the bed "
                                                  "advances under the drag until it is at rest)");
        r.twoWay = *v == "two-way";
    }
    r.demTimePerExchange = f.number("dem_time_per_exchange_s", 1e-6, 1.0, "s (two-way: DEM time per exchange)");
    if (auto v = f.number("max_exchanges", 1.0, 1e6, "(two-way: exchanges at most, a whole number)")) {
        if (*v != std::floor(*v)) f.fail("max_exchanges", fmt::format("{:g}", *v), "a whole number");
        r.maxExchanges = static_cast<int>(*v);
    }
    if (!r.twoWay && (r.demTimePerExchange || r.maxExchanges))
        f.fail(r.maxExchanges ? "max_exchanges" : "dem_time_per_exchange_s", "given", "only with coupling = \"two-way\"");
    f.finish();
}

}  // namespace

RunRecipe parseRunRecipe(const std::string& tomlText, const std::string& source)
{
    toml::table root;
    try {
        root = toml::parse(tomlText, source);
    } catch (const toml::parse_error& e) {
        throw RunRecipeError(fmt::format("{}: not valid TOML: {} (line {})", source, e.description(),
                                         e.source().begin.line));
    }
    RunRecipe r;
    r.source = source;
    for (const auto& [k, _] : root) {
        const std::string key(k.str());
        if (key != "granulation" && key != "pot" && key != "dem" && key != "flow")
            throw RunRecipeError(fmt::format("{}: unknown table [{}]: allowed [granulation], [pot], [dem], [flow]", source,
                                             config::messageText(key)));
    }
    if (!root["granulation"].as_table())
        throw RunRecipeError(fmt::format("{}: a run recipe needs a [granulation] table (blend, material)", source));

    readGranulation(root["granulation"].as_table(), r);
    readPot(root["pot"].as_table(), r);
    readDem(root["dem"].as_table(), r);
    readFlow(root["flow"].as_table(), r);

    if (r.freeboard <= r.dropHeight)
        throw RunRecipeError(fmt::format("{}: pot.freeboard_mm = {:g} must exceed dem.drop_height_mm = {:g} (the pour zone "
                                         "sits in the freeboard above the fill height)",
                                         source, r.freeboard / kMm, r.dropHeight / kMm));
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
