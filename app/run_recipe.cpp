#include "run_recipe.hpp"

#include "sinterbed/granulation/blend_file.hpp"
#include "sinterbed/granulation/coarse_graining.hpp"
#include "sinterbed/granulation/log_uniform_law.hpp"
#include "sinterbed/granulation/material_file.hpp"
#include "sinterbed/granulation/message_text.hpp"
#include "sinterbed/granulation/sauter_mean.hpp"
#include "sinterbed/granulation/truncation.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>
#include <variant>
#include <vector>

namespace sinterbed::app {
namespace gran = sinterbed::granulation;

namespace {

constexpr double kMm = 1e-3;
constexpr double kPaPerMmH2O = 9.80665;
// Pour zone bottom above the bed top (pour.follow_gap): with the zone's own height (80 mm)
// and the 1 m/s release speed the granules land at 1.6 m/s at most.
constexpr double kFollowGap = 0.005;

// One table of the recipe; every key read is ticked off so that typos are errors.
class Table {
public:
    Table(const toml::table* t, std::string name, const std::string& source)
        : t_(t), name_(std::move(name)), source_(source) {}

    [[noreturn]] void fail(const std::string& key, const std::string& value, const std::string& allowed) const
    {
        throw RunRecipeError(fmt::format("{}: {}.{} = {}: allowed {}", source_, name_, gran::messageText(key), value,
                                         allowed));
    }
    // A string value as the file has it, quoted.
    static std::string quoted(const std::string& v) { return "\"" + gran::messageText(v) + "\""; }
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
                throw RunRecipeError(fmt::format("{}: unknown key {}.{}", source_, name_, gran::messageText(key)));
        }
    }

private:
    static std::string describe(const toml::node& n)
    {
        std::ostringstream os;
        n.visit([&](const auto& v) { os << v; });
        return gran::messageText(os.str());
    }
    const toml::table* t_;
    std::string name_;
    const std::string& source_;
    std::vector<std::string> used_;
};

double smallestSizeWithMass(const gran::SizeDistribution& d)
{
    double lo = d.topSize_m();
    for (const auto& c : d.classes())
        if (c.mass_percent > 0) lo = std::min(lo, c.lower_m);
    return lo;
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
                                             gran::messageText(key)));
    }
    if (!root["granulation"].as_table())
        throw RunRecipeError(fmt::format("{}: a run recipe needs a [granulation] table (blend, material)", source));

    Table g(root["granulation"].as_table(), "granulation", source);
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

    Table p(root["pot"].as_table(), "pot", source);
    if (auto v = p.number("diameter_mm", 1.0, 5000.0, "mm")) r.potDiameter = *v * kMm;
    if (auto v = p.number("bed_height_mm", 1.0, 5000.0, "mm")) r.bedHeight = *v * kMm;
    if (auto v = p.number("freeboard_mm", 1.0, 5000.0, "mm")) r.freeboard = *v * kMm;
    p.finish();

    Table d(root["dem"].as_table(), "dem", source);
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

    Table f(root["flow"].as_table(), "flow", source);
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

namespace {

// (a name too long for the file system is no file, not a filesystem_error)
bool isRegularFile(const std::filesystem::path& p)
{
    std::error_code ec;
    return std::filesystem::is_regular_file(p, ec);
}

// The file a recipe's blend or material names, or nothing when it is a name in the data folder.
// A relative path is read beside the recipe, as a pack recipe's STL walls are, so that a recipe
// and its files move together; one that only exists from the working folder is still taken.
std::optional<std::filesystem::path> besideRecipe(const std::string& file, const std::string& recipe)
{
    const std::filesystem::path p(file);
    const std::filesystem::path beside = std::filesystem::path(recipe).parent_path() / p;
    if (p.is_absolute()) return p;
    if (isRegularFile(beside)) return beside;
    if (isRegularFile(p)) return p;
    if (file.find('/') != std::string::npos) return beside;  // "cannot open" names where it was looked for
    return std::nullopt;
}

}  // namespace

PreparedGranules prepareGranules(const RunRecipe& r)
{
    const auto blendFile = besideRecipe(r.blend, r.source), materialFile = besideRecipe(r.material, r.source);
    const gran::SieveTable table = blendFile ? gran::loadBlendFile(*blendFile) : gran::loadBlendByName(r.blend);
    gran::MaterialSet m = materialFile ? gran::loadMaterialFile(*materialFile) : gran::loadMaterialByName(r.material);
    if (r.youngModulus) m.young_modulus_pa = *r.youngModulus;
    if (r.rollingFriction) m.rolling_resistance = *r.rollingFriction;
    if (r.adhesion == "capillary") {
        // The bridges' water is the moisture's free share: a material without moisture has none.
        if (!m.moisture)
            throw RunRecipeError(fmt::format("{}: dem.adhesion = \"capillary\": material '{}' declares no moisture "
                                             "(material.moisture_percent and free_water_fraction), which the "
                                             "bridges' water comes from",
                                             r.source, m.name));
        if (!std::holds_alternative<gran::CapillaryBridge>(m.adhesion))
            m.adhesion = gran::CapillaryBridge{gran::kWaterSurfaceTension_n_m, 0.0, 0.0};
        if (r.forceFraction || r.adhesionRange)
            throw RunRecipeError(fmt::format("{}: dem.force_fraction / dem.adhesion_range_mm are for a force-fraction "
                                             "adhesion, not with dem.adhesion = \"capillary\"",
                                             r.source));
    } else if (r.adhesion == "none") {
        if (r.forceFraction || r.adhesionRange)
            throw RunRecipeError(fmt::format("{}: dem.force_fraction / dem.adhesion_range_mm are for a force-fraction "
                                             "adhesion, not with dem.adhesion = \"none\"",
                                             r.source));
        m.adhesion = gran::NoAdhesion{};
    } else if (r.adhesion == "force-fraction" && !std::holds_alternative<gran::ConstantForceFraction>(m.adhesion)) {
        if (!r.forceFraction || !r.adhesionRange)
            throw RunRecipeError(fmt::format("{}: dem.adhesion = \"force-fraction\": material '{}' has '{}', so "
                                             "dem.force_fraction and dem.adhesion_range_mm must give the law's values",
                                             r.source, m.name, gran::adhesionLawName(m.adhesion)));
        m.adhesion = gran::ConstantForceFraction{*r.forceFraction, *r.adhesionRange};
    }
    if (r.forceFraction || r.adhesionRange) {
        auto* ff = std::get_if<gran::ConstantForceFraction>(&m.adhesion);
        if (!ff)
            throw RunRecipeError(fmt::format("{}: dem.force_fraction / dem.adhesion_range_mm need a material with the "
                                             "constant_force_fraction adhesion law; material '{}' has '{}'",
                                             r.source, m.name, gran::adhesionLawName(m.adhesion)));
        if (r.forceFraction) ff->force_fraction = *r.forceFraction;
        if (r.adhesionRange) ff->range_m = *r.adhesionRange;
    }

    const gran::SizeDistribution full = gran::SizeDistribution::fromSieveTable(table);
    // Truncation splits a class by mass; the cut only falls inside a class when it is not a
    // sieve aperture (the study's 0.5 mm is one), and then the mass-log-uniform split is used.
    const gran::LogUniformLaw law;
    gran::SizeDistribution used = full;
    if (r.cutSize > 0) {
        if (r.cutSize <= full.bottomSize_m() || r.cutSize >= full.topSize_m())
            throw RunRecipeError(fmt::format("{}: granulation.cut_mm = {:g}: allowed 0 (no cut) or {:g} .. {:g} mm (inside "
                                             "the blend's sizes)",
                                             r.source, r.cutSize / kMm, full.bottomSize_m() / kMm, full.topSize_m() / kMm));
        used = gran::truncateBelow(full, r.cutSize, law);
    }
    if (r.coarseGraining != 1.0) {
        used = gran::coarseGrain(used, r.coarseGraining);
        m = gran::coarseGrain(m, r.coarseGraining);
    }
    const double dmax = used.topSize_m();
    if (dmax >= r.potDiameter)
        throw RunRecipeError(fmt::format("{}: the largest particle ({:g} mm) does not fit the pot (pot.diameter_mm = {:g})",
                                         r.source, dmax / kMm, r.potDiameter / kMm));
    if (dmax >= r.bedHeight)
        throw RunRecipeError(fmt::format("{}: pot.bed_height_mm = {:g} is below the largest particle ({:g} mm)", r.source,
                                         r.bedHeight / kMm, dmax / kMm));
    PreparedGranules out{m, used, 0, 0};
    out.sauterFull = gran::sauterMeanByClassMeans(full).diameter_m;
    out.sauterUsed = gran::sauterMeanByClassMeans(used).diameter_m;
    return out;
}

std::string packRecipeToml(const RunRecipe& r, const PreparedGranules& g)
{
    const gran::MaterialSet& m = g.material;
    const double dmax = g.distribution.topSize_m();
    const double potHeight = r.bedHeight + r.freeboard;
    const double R = 0.5 * r.potDiameter;
    std::string adhesion = "none", adhesionParams, adhesionWallParams, liquid;
    std::string timeStep = "# 0.15 of the Rayleigh time (the LIGGGHTS guideline, and the glass-bead protocol) and of\n"
                           "# the linear contact's duration: 6.7 steps per contact.\n"
                           "safety_rayleigh = 0.15\nsafety_contact = 0.15\n";
    if (const auto* a = std::get_if<gran::ConstantForceFraction>(&m.adhesion)) {
        adhesion = "force-fraction";
        adhesionParams = fmt::format("adhesion_params = {{ force_fraction = {}, distance = {} }}", a->force_fraction, a->range_m);
        adhesionWallParams = adhesionParams;
    } else if (const auto* l = std::get_if<gran::LinearCohesion>(&m.adhesion)) {
        adhesion = "linear-cohesion";
        adhesionParams = fmt::format("adhesion_params = {{ pull_off_force = {}, pull_off_distance = {} }}",
                                     l->pull_off_force_n, l->pull_off_distance_m);
        // The upscaling study's particle-wall values: F0_pw = 2 F0, D0_pw = 0.8 D0.
        adhesionWallParams = fmt::format("adhesion_params = {{ pull_off_force = {}, pull_off_distance = {} }}",
                                         2 * l->pull_off_force_n, 0.8 * l->pull_off_distance_m);
    } else if (const auto* j = std::get_if<gran::JkrCohesion>(&m.adhesion)) {
        adhesion = "jkr-simplified";
        adhesionParams = fmt::format("adhesion_params = {{ cohesion_energy_density = {} }}", j->cohesion_energy_density_j_m3);
        adhesionWallParams = adhesionParams;
    } else if (const auto* c = std::get_if<gran::CapillaryBridge>(&m.adhesion)) {
        // The DEM carries the liquid on the granules and forms each bridge from it: a fixed bridge
        // volume has nothing to map to, the moisture does.
        if (!m.moisture)
            throw RunRecipeError(fmt::format("{}: material '{}' uses capillary bridges of a fixed volume and declares no "
                                             "moisture; the DEM forms bridges from the granules' free water: give the "
                                             "material moisture_percent and free_water_fraction (granulation/README.md)",
                                             r.source, m.name));
        const double lf = gran::freeLiquidFraction(m);
        if (lf > 0.5)
            throw RunRecipeError(fmt::format("{}: material '{}': moisture_percent = {:g} with free_water_fraction = {:g} puts "
                                             "{:.3g} of the granule volume in free water: allowed at most 0.5 (bridges are "
                                             "pendular; a granule that wet is a slurry)",
                                             r.source, m.name, m.moisture->moisture_percent,
                                             m.moisture->free_water_fraction, lf));
        adhesion = "capillary";
        // The same bridges against the steel wall and grid (the sphere-plate law, docs/theory).
        adhesionParams = fmt::format("adhesion_params = {{ surface_tension = {}, contact_angle = {}, bridge_fraction = {} }}",
                                     c->surface_tension_n_m, c->contact_angle_rad, c->bridge_fraction);
        adhesionWallParams = adhesionParams;
        // Bridges hold the contacts closed under 10-20 weights of a fine granule, where the
        // damped spring (e = 0.1, a damping ratio of 0.6) at 0.15 of its contact time is not
        // stable for a fine with several contacts: a pour of 1 mm granules never settled at
        // 0.15 (0.13 m/s mean speed after 1 s), settled at 0.075 with the porosity of a pour at
        // 0.03 (0.5036 against 0.5033), and at 0.1 came out 0.04 looser.
        timeStep = "# half the force-fraction runs' 0.15 of the Rayleigh time and of the contact's duration:\n"
                   "# 13 steps per contact. Capillary bridges hold the contacts closed under forces of\n"
                   "# 10-20 weights of a fine, and the damped spring at 0.15 is not stable there.\n"
                   "safety_rayleigh = 0.075\nsafety_contact = 0.075\n";
        liquid = fmt::format("# free water: {:g} % moisture (wet basis), {:g} of it on the surfaces: {:.6g} of the\n"
                             "# granule volume, a film of one thickness on every granule (liquid ~ d^2)\n"
                             "liquid_fraction = {:.9g}\nliquid_split = \"surface\"\n",
                             m.moisture->moisture_percent, m.moisture->free_water_fraction, lf, lf);
    }
    std::string sieve;
    for (const auto& c : g.distribution.classes()) {
        if (c.mass_percent <= 0) continue;
        sieve += fmt::format("  {{ lower = {:.9g}, upper = {:.9g}, mass_fraction = {:.9g} }},\n", c.lower_m, c.upper_m,
                             c.mass_percent / g.distribution.totalMassPercent());
    }
    const double wallMu = r.wallFriction.value_or(m.static_friction);
    const std::string rolling = m.rolling_resistance > 0 ? "constant-torque" : "none";
    std::string interactions;
    for (const auto& [pairs, params] : {std::pair{"particle-particle", adhesionParams}, {"particle-wall", adhesionWallParams}}) {
        const bool wall = std::string(pairs) == "particle-wall";
        interactions += fmt::format(R"([[interactions]]
materials = ["{0}", "{1}"]
pairs = "{2}"
normal = "{3}"
tangential = "history"
rolling = "{4}"
adhesion = "{5}"
restitution = {6}
friction = {7}
rolling_friction = {8}
{9}

)",
                                    m.name, wall ? "steel" : m.name, pairs, r.normalLaw, rolling, adhesion, m.restitution,
                                    wall ? wallMu : m.static_friction, m.rolling_resistance, params);
    }
    return fmt::format(
        R"(# DEM pack recipe written by `sinterbed run` from {source}
# blend {blend}, material {mat}{cut}, coarse graining {alpha:g};
# Sauter mean {sfull:.4f} mm (blend), {sused:.4f} mm (what is packed).
# Walls and grid: steel (E 200 GPa, in series with the granules: effectively rigid).
# Wall friction {wallMu:g}{wallNote}.
seed = {seed}

[[materials]]
name = "{mat}"
density = {rho}
youngs_modulus = {E}
poisson_ratio = {nu}
{liquid}
[[materials]]
name = "steel"
density = 7850.0
youngs_modulus = 2.0e11
poisson_ratio = 0.3

{interactions}[pot]
diameter = {D:.9g}
height = {H:.9g}
wall_material = "steel"
grid_material = "steel"
# A lid at the pot's rim, above the pour zone: a fine granule squeezed out of the bed
# (tens of m/s with the full distribution's 1/80 fines) bounces back instead of leaving.
top_plane = true
top_material = "steel"

[particles]
material = "{mat}"
within_class = "{within}"
sieve = [
{sieve}]

[pour]
zone_radius = {zr:.9g}
zone_bottom = {zb:.9g}
zone_top = {zt:.9g}
mass_rate = {rate}
batch_interval = 0.015
initial_velocity = -1.0
# The zone rides {gap:g} mm above the bed top: soft granules land at 1.6 m/s at most.
follow_gap = {gapm:.9g}
target_height = {hbed:.9g}

[settle]
# Settled: mean kinetic energy below 1e-10 J per particle (a 4 mm granule at 2 mm/s) and
# nothing flying (0.5 m/s). A soft adhesive bed keeps a few rattling fines faster than the
# packer's default 1 mm/s long after the bed itself has come to rest.
min_time = {tsettle}
max_time = {tmax}
kinetic_energy_per_particle = 1e-10
max_speed = 0.5
{fastMass}
[time_step]
{timeStep}
[checks]
# Soft granules (E ~ 0.1 MPa): a fine granule under a coarse one is squashed by far more
# than half its radius (10 mm on 0.5 mm alone: 0.2 mm at rest); the spring model allows it.
# Caught in an impact between two coarse granules it is squashed through: two 10 mm
# granules meeting at 1.6 m/s overlap by ~1 mm (v sqrt(m*/k), k = E d / 2), 4 radii of a
# 0.5 mm fine. So the limit is 5 radii when the size ratio exceeds 10; energy creation is
# still caught by the speed check.
max_overlap_ratio = {overlapLimit:g}
{speedLimit}
{embedding}
{engine}[neighbor]
# Verlet skin in smallest diameters: 1.5 mm for the 0.5 mm cut. The list is rebuilt when a
# particle has moved half of it; 0.25 d_min would rebuild it almost every step of the pour.
skin = {skin:.4g}

[output]
vtp = true
# a checkpoint every 0.05 s of simulated time: a killed run continues from it
checkpoint_interval = 0.05
snapshot_interval = {snapshot}
)",
        fmt::arg("source", r.source), fmt::arg("blend", r.blend), fmt::arg("mat", m.name),
        fmt::arg("cut", r.cutSize > 0 ? fmt::format(", truncated below {:g} mm", r.cutSize / kMm) : ", full distribution"),
        fmt::arg("alpha", r.coarseGraining), fmt::arg("sfull", g.sauterFull / kMm), fmt::arg("sused", g.sauterUsed / kMm),
        fmt::arg("wallMu", wallMu), fmt::arg("wallNote", r.wallFriction ? "" : " (not published: the granules' own)"),
        fmt::arg("seed", r.seed), fmt::arg("snapshot", r.snapshotInterval), fmt::arg("within", r.withinClass), fmt::arg("rho", m.density_kg_m3), fmt::arg("E", m.young_modulus_pa),
        fmt::arg("nu", m.poisson_ratio), fmt::arg("liquid", liquid), fmt::arg("timeStep", timeStep), fmt::arg("interactions", interactions), fmt::arg("D", r.potDiameter),
        fmt::arg("H", potHeight), fmt::arg("sieve", sieve), fmt::arg("zr", R - 0.6 * dmax),
        fmt::arg("zb", potHeight - r.dropHeight), fmt::arg("zt", potHeight - 0.6 * dmax), fmt::arg("rate", r.pourRate),
        fmt::arg("hbed", r.bedHeight), fmt::arg("gap", 1e3 * kFollowGap), fmt::arg("gapm", kFollowGap), fmt::arg("tsettle", r.settleTime),
        fmt::arg("fastMass", r.settleFastMassFraction > 0
                                 ? fmt::format("# dem.settle_fast_mass_fraction: free fines still falling through the pores\n"
                                               "# (up to this share of the mass) do not hold the settle back\n"
                                               "fast_mass_fraction = {:g}\n", r.settleFastMassFraction)
                                 : std::string()),
        fmt::arg("overlapLimit", dmax / smallestSizeWithMass(g.distribution) > 10 ? 5.0 : 2.0),
        // A squeezed fine granule (size ratio 80 in the full distribution) is shot out fast
        // when the coarse ones around it shift: allow it rather than stop the pour.
        fmt::arg("speedLimit", dmax / smallestSizeWithMass(g.distribution) > 25 ? "max_speed = 60.0\n" : ""), fmt::arg("skin", std::clamp(1.5e-3 / smallestSizeWithMass(g.distribution), 0.25, 10.0)), fmt::arg("tmax", std::max(1.0, 4 * r.settleTime)),
        fmt::arg("engine", r.engine == "lammps" ? fmt::format("[engine]\n# dem.engine: the pack runs as a LAMMPS deck (lammps/in.pack beside the bed)\n"
                                                        "kind = \"lammps\"\nranks = {}\n\n", r.ranks)
                                            : std::string()),
        fmt::arg("embedding", r.embedFines ? "[embedding]\n"
                                             "# A fine whose centre a granule 4x its size or more has reached joins it (the\n"
                                             "# moist adhering layer; dem/README.md \"Embedded fines\"): a spring E d cannot\n"
                                             "# hold a 0.125 mm fine between two soft 10 mm granules. dem.embed_fines = false\n"
                                             "# turns it off.\n"
                                             "enabled = true\n"
                                             "min_size_ratio = 4.0\n"
                                             "overlap_of_radius = 1.0\n"
                                           : ""));
}

}  // namespace sinterbed::app
