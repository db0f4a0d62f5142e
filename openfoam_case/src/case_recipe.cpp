// Reads a pot-grate case recipe (TOML). Lengths in the file are in mm and the
// suction in mm H2O, as a pot-grate operator states them; they become SI here.
#include "sinterbed/foamcase/pot_grate_case.hpp"
#include "sinterbed/config/message_text.hpp"

#include <fmt/format.h>
#include <toml++/toml.h>

#include <cmath>
#include <map>
#include <set>
#include <stdexcept>

namespace sinterbed::foamcase {

namespace {

using config::messageText;

// Rejects keys a table does not know, so a typo never passes silently.
void onlyKeys(const toml::table& t, const std::string& section, const std::set<std::string>& allowed)
{
    for (const auto& [key, value] : t) {
        if (allowed.count(std::string(key.str())) == 0) {
            std::string list;
            for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
            throw std::invalid_argument(
                fmt::format("{}.{}: unknown entry; allowed entries are {}", section, messageText(key.str()), list));
        }
    }
}

double number(const toml::table& t, const std::string& section, const char* key, double fallback)
{
    const toml::node* n = t.get(key);
    if (!n) return fallback;
    if (auto v = n->value<double>()) return *v;
    throw std::invalid_argument(fmt::format("{}.{}: must be a number", section, key));
}

std::string text(const toml::table& t, const std::string& section, const char* key, const std::string& fallback)
{
    const toml::node* n = t.get(key);
    if (!n) return fallback;
    if (auto v = n->value<std::string>()) return *v;
    throw std::invalid_argument(fmt::format("{}.{}: must be a string", section, key));
}

// A whole number that fits an int (iteration counts, sample counts): 1e300 or 2.5 is an
// error, not an overflowed or truncated int.
int integer(const toml::table& t, const std::string& section, const char* key, int fallback)
{
    const toml::node* n = t.get(key);
    if (!n) return fallback;
    const auto v = n->value<double>();
    if (!v) throw std::invalid_argument(fmt::format("{}.{}: must be a number", section, key));
    if (!(std::abs(*v) <= 2147483647.0) || *v != std::floor(*v))
        throw std::invalid_argument(fmt::format("{}.{} = {}: must be a whole number between -2147483647 and "
                                                "2147483647", section, key, *v));
    return int(*v);
}

const toml::table& section(const toml::table& root, const char* name)
{
    static const toml::table empty;
    const toml::node* n = root.get(name);
    if (!n) return empty;
    if (const toml::table* t = n->as_table()) return *t;
    throw std::invalid_argument(fmt::format("[{}]: must be a table", name));
}

constexpr double mm = 1e-3;

toml::table parseRecipe(const std::filesystem::path& file)
{
    try {
        return toml::parse_file(file.string());
    } catch (const toml::parse_error& e) {
        throw std::invalid_argument(fmt::format("{}: {} (line {})", messageText(file.string()), e.description(),
                                                e.source().begin.line));
    }
}

void readPot(const toml::table& root, PotGeometry& p)
{
    const auto& pot = section(root, "pot");
    onlyKeys(pot, "pot", {"diameter_mm", "bed_height_mm", "freeboard_mm", "plenum_mm"});
    p.diameter = mm * number(pot, "pot", "diameter_mm", p.diameter / mm);
    p.bedHeight = mm * number(pot, "pot", "bed_height_mm", p.bedHeight / mm);
    p.freeboard = mm * number(pot, "pot", "freeboard_mm", p.freeboard / mm);
    p.plenum = mm * number(pot, "pot", "plenum_mm", p.plenum / mm);
}

void readMesh(const toml::table& root, MeshSpec& m)
{
    const auto& mesh = section(root, "mesh");
    onlyKeys(mesh, "mesh", {"cell_size_mm", "axial_cell_size_mm", "inner_square", "wall_grading"});
    m.cellSize = mm * number(mesh, "mesh", "cell_size_mm", m.cellSize / mm);
    m.axialCellSize = mm * number(mesh, "mesh", "axial_cell_size_mm", m.axialCellSize / mm);
    m.innerSquare = number(mesh, "mesh", "inner_square", m.innerSquare);
    m.wallGrading = number(mesh, "mesh", "wall_grading", m.wallGrading);
}

void readFlow(const toml::table& root, FlowSpec& f)
{
    const auto& flow = section(root, "flow");
    onlyKeys(flow, "flow", {"drive", "superficial_velocity", "suction_mmH2O", "temperature_K",
                            "ambient_pressure_Pa", "density", "rho", "effective_viscosity_factor", "drag",
                            "ergun_preset", "ergun_A", "ergun_B"});
    const std::string drive = text(flow, "flow", "drive", "velocity");
    if (drive == "velocity") f.drive = Drive::Velocity;
    else if (drive == "suction") f.drive = Drive::Suction;
    else throw std::invalid_argument(
        fmt::format("flow.drive = '{}': allowed values are velocity, suction", messageText(drive)));
    f.superficialVelocity = number(flow, "flow", "superficial_velocity", f.superficialVelocity);
    f.suction = 9.80665 * number(flow, "flow", "suction_mmH2O", f.suction / 9.80665);
    f.temperature = number(flow, "flow", "temperature_K", f.temperature);
    f.ambientPressure = number(flow, "flow", "ambient_pressure_Pa", f.ambientPressure);
    f.density = text(flow, "flow", "density", f.density);
    f.rho = number(flow, "flow", "rho", f.rho);
    f.effectiveViscosityFactor = number(flow, "flow", "effective_viscosity_factor", f.effectiveViscosityFactor);
    f.drag = text(flow, "flow", "drag", f.drag);
    f.ergunPreset = text(flow, "flow", "ergun_preset", f.ergunPreset);
    if (flow.get("ergun_A")) f.ergunA = number(flow, "flow", "ergun_A", 0);
    if (flow.get("ergun_B")) f.ergunB = number(flow, "flow", "ergun_B", 0);
}

// FILE: the recipe, whose folder the bed's files are relative to.
void readBed(const toml::table& root, const std::filesystem::path& file, BedSpec& b)
{
    const auto& bed = section(root, "bed");
    onlyKeys(bed, "bed", {"source", "porosity", "particle_diameter_mm", "sphericity", "radial_profile",
                          "wall_porosity", "decay_length_mm", "end_cells", "switching", "bed_file",
                          "smoothing_width", "samples_per_particle", "coupling", "checkpoint_file",
                          "coupling_interval", "dem_time_per_exchange", "settled_displacement", "max_exchanges"});
    b.source = text(bed, "bed", "source", b.source);
    b.porosity = number(bed, "bed", "porosity", b.porosity);
    b.particleDiameter = mm * number(bed, "bed", "particle_diameter_mm", b.particleDiameter / mm);
    b.sphericity = number(bed, "bed", "sphericity", b.sphericity);
    b.radialProfile = text(bed, "bed", "radial_profile", b.radialProfile);
    b.wallPorosity = number(bed, "bed", "wall_porosity", b.wallPorosity);
    b.decayLength = mm * number(bed, "bed", "decay_length_mm", b.decayLength / mm);
    b.endCells = text(bed, "bed", "end_cells", b.endCells);
    b.switching = text(bed, "bed", "switching", b.switching);
    // Files named in a recipe are relative to the recipe's folder (the case gets a copy).
    auto besideRecipe = [&](const std::string& name) {
        if (name.empty() || std::filesystem::path(name).is_absolute()) return name;
        return (std::filesystem::absolute(file).parent_path() / name).lexically_normal().string();
    };
    b.bedFile = besideRecipe(text(bed, "bed", "bed_file", b.bedFile));
    b.smoothingWidth = number(bed, "bed", "smoothing_width", b.smoothingWidth);
    b.samplesPerParticle = integer(bed, "bed", "samples_per_particle", b.samplesPerParticle);
    b.coupling = text(bed, "bed", "coupling", b.coupling);
    b.checkpointFile = besideRecipe(text(bed, "bed", "checkpoint_file", b.checkpointFile));
    b.couplingInterval = integer(bed, "bed", "coupling_interval", b.couplingInterval);
    b.demTimePerExchange = number(bed, "bed", "dem_time_per_exchange", b.demTimePerExchange);
    b.settledDisplacement = number(bed, "bed", "settled_displacement", b.settledDisplacement);
    b.maxExchanges = integer(bed, "bed", "max_exchanges", b.maxExchanges);
}

void readSolver(const toml::table& root, SolverSpec& s)
{
    const auto& sv = section(root, "solver");
    onlyKeys(sv, "solver", {"steady", "max_iterations", "pressure_drop_tolerance", "pressure_drop_window",
                            "residual_tolerance", "write_interval", "end_time", "delta_t", "np"});
    // as_boolean, not value<bool>: toml++ converts a number to a bool, and steady = 1 is a typo.
    if (const toml::node* n = sv.get("steady")) {
        const auto* v = n->as_boolean();
        if (!v) throw std::invalid_argument("solver.steady: must be true or false (a TOML boolean, not a number or string)");
        s.steady = v->get();
    }
    s.maxIterations = integer(sv, "solver", "max_iterations", s.maxIterations);
    s.pressureDropTolerance = number(sv, "solver", "pressure_drop_tolerance", s.pressureDropTolerance);
    s.pressureDropWindow = integer(sv, "solver", "pressure_drop_window", s.pressureDropWindow);
    s.residualTolerance = number(sv, "solver", "residual_tolerance", s.residualTolerance);
    s.writeInterval = integer(sv, "solver", "write_interval", s.writeInterval);
    s.transientEndTime = number(sv, "solver", "end_time", s.transientEndTime);
    s.transientDeltaT = number(sv, "solver", "delta_t", s.transientDeltaT);
    s.np = integer(sv, "solver", "np", s.np);
}

}  // namespace

CaseSpec loadCaseRecipe(const std::filesystem::path& file)
{
    const toml::table root = parseRecipe(file);
    onlyKeys(root, "recipe", {"pot", "mesh", "flow", "bed", "solver"});
    CaseSpec c;
    readPot(root, c.pot);
    readMesh(root, c.mesh);
    readFlow(root, c.flow);
    readBed(root, file, c.bed);
    readSolver(root, c.solver);
    validate(c);
    return c;
}

}  // namespace sinterbed::foamcase
