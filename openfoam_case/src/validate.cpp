// Checks a pot-grate case specification before anything is written: each field against the
// range its table declares (case_fields.cpp), then the rules between fields, among them a
// mesh small enough to build. Every message names the recipe key and shows the value in the
// recipe's unit, whether the spec was read from a recipe or built from command-line options.
#include "block_mesh_dict.hpp"
#include "sinterbed/foamcase/case_fields.hpp"

#include <fmt/format.h>

namespace sinterbed::foamcase {

namespace {

using config::numberText;
using config::quotedText;

// A length as the recipe writes it.
std::string mm(double metres) { return numberText(metres / config::unit::millimetre.toSi); }
std::string mmH2O(double pascals) { return numberText(pascals / config::unit::millimetreOfWater.toSi); }

void checkMesh(const CaseSpec& c, const std::string& src)
{
    const auto& t = meshTable();
    if (c.mesh.axialCellSize > c.pot.bedHeight)
        t.refuse(src, "axial_cell_size_mm", mm(c.mesh.axialCellSize),
                 fmt::format("0 (the cell size) or at most the bed height (pot.bed_height_mm = {}), so that the bed "
                             "has at least one layer of cells", mm(c.pot.bedHeight)));
    if (c.mesh.cellSize > 0.25 * c.pot.diameter)
        t.refuse(src, "cell_size_mm", mm(c.mesh.cellSize),
                 fmt::format("at most a quarter of the pot diameter (pot.diameter_mm = {})", mm(c.pot.diameter)));
    // Before any int is made of a cell count: a tiny cell size overflows them.
    const double cells = meshCellCount(c.pot, c.mesh);
    if (!(cells <= limits::maxCells)) {
        const double dz = c.mesh.axialCellSize > 0 ? c.mesh.axialCellSize : c.mesh.cellSize;
        t.refuse(src, "cell_size_mm", mm(c.mesh.cellSize),
                 fmt::format("larger cells: with axial cells of {} mm the {:.4g} mm x {:.4g} mm pot would have {:.3g} "
                             "cells, more than the limit of {:.3g} (about 1 kB of memory each)",
                             mm(dz), c.pot.diameter * 1e3, (c.pot.plenum + c.pot.bedHeight + c.pot.freeboard) * 1e3,
                             cells, limits::maxCells));
    }
}

void checkSuction(const CaseSpec& c, const std::string& src)
{
    const FlowSpec& f = c.flow;
    if (f.drive != Drive::Suction) return;
    const std::string ambient = fmt::format("flow.ambient_pressure_pa = {} Pa", numberText(f.ambientPressure));
    if (f.suction >= f.ambientPressure)
        flowTable().refuse(src, "suction_mm_h2o", mmH2O(f.suction),
                           fmt::format("below the ambient pressure ({}, {} mm H2O)", ambient, mmH2O(f.ambientPressure)));
    const double most = limits::maxSuctionFraction * f.ambientPressure;
    if (f.suction > most)
        flowTable().refuse(src, "suction_mm_h2o", mmH2O(f.suction),
                           fmt::format("at most half the ambient pressure, {} mm H2O ({}): the solver's one gas "
                                       "density, at the mean bed pressure, holds only while the density changes "
                                       "little through the bed",
                                       mmH2O(most), ambient));
}

void checkErgun(const FlowSpec& f, const std::string& src)
{
    const auto& t = flowTable();
    const bool a = bool(f.ergunA), b = bool(f.ergunB), preset = !f.ergunPreset.empty();
    if (f.drag != "Ergun" && (preset || a || b)) {
        const char* key = preset ? "ergun_preset" : a ? "ergun_A" : "ergun_B";
        const std::string shown = preset ? quotedText(f.ergunPreset) : numberText(a ? *f.ergunA : *f.ergunB);
        t.refuse(src, key, shown, fmt::format("only with flow.drag = \"Ergun\" (Ergun's constants), not with flow.drag = {}",
                                              quotedText(f.drag)));
    }
    if (preset && (a || b))
        t.refuse(src, "ergun_preset", quotedText(f.ergunPreset),
                 "a preset or flow.ergun_A and flow.ergun_B, not both");
    if (a != b)
        t.refuse(src, a ? "ergun_A" : "ergun_B", numberText(a ? *f.ergunA : *f.ergunB),
                 fmt::format("only together with flow.{}: Ergun's constants need both A and B (or a preset)",
                             a ? "ergun_B" : "ergun_A"));
}

void checkDrag(const CaseSpec& c, const std::string& src)
{
    checkErgun(c.flow, src);
    if (c.bed.switching != "sharp" && c.flow.drag != "Gidaspow")
        bedTable().refuse(src, "switching", quotedText(c.bed.switching),
                          fmt::format("only with flow.drag = \"Gidaspow\" (the switch at alpha = 0.8 is its), not "
                                      "with flow.drag = {}", quotedText(c.flow.drag)));
    // The wall's loosening is in Eisfeld and Schnitzlein's correlation for the whole bed.
    if (c.flow.drag == "EisfeldSchnitzlein" && c.bed.radialProfile != "none")
        bedTable().refuse(src, "radial_profile", quotedText(c.bed.radialProfile),
                          "\"none\" with flow.drag = \"EisfeldSchnitzlein\": that law already holds the wall's "
                          "effect on the whole bed, so the wall would count twice");
}

void checkBed(const CaseSpec& c, const std::string& src)
{
    const auto& t = bedTable();
    const BedSpec& b = c.bed;
    if (b.particleDiameter >= c.pot.diameter)
        t.refuse(src, "particle_diameter_mm", mm(b.particleDiameter),
                 fmt::format("smaller than the pot diameter (pot.diameter_mm = {})", mm(c.pot.diameter)));
    if (b.decayLength > 0.5 * c.pot.diameter)
        t.refuse(src, "decay_length_mm", mm(b.decayLength),
                 fmt::format("at most the pot's radius, {} mm (pot.diameter_mm = {})", mm(0.5 * c.pot.diameter),
                             mm(c.pot.diameter)));
    if (b.source == "registry" && b.bedFile.empty())
        t.refuse(src, "source", quotedText(b.source), "only with bed.bed_file, the DEM bed (HDF5)");
    if (b.coupling == "two-way" && b.source != "registry")
        t.refuse(src, "coupling", quotedText(b.coupling),
                 fmt::format("only with a DEM bed (bed.source = \"registry\", --bed-file), not with bed.source = {}",
                             quotedText(b.source)));
}

void checkSolver(const CaseSpec& c, const std::string& src)
{
    const SolverSpec& s = c.solver;
    if (s.transientDeltaT > s.transientEndTime)
        solverTable().refuse(src, "delta_t_s", numberText(s.transientDeltaT),
                             fmt::format("at most solver.end_time_s = {}", numberText(s.transientEndTime)));
    const double steps = s.transientEndTime / s.transientDeltaT;
    if (!s.steady && !(steps <= limits::maxTransientSteps))
        solverTable().refuse(src, "end_time_s", numberText(s.transientEndTime),
                             fmt::format("at most {:.3g} steps of solver.delta_t_s = {}: {:.3g} time steps, more "
                                         "than the limit of {:.3g}",
                                         limits::maxTransientSteps, numberText(s.transientDeltaT), steps,
                                         limits::maxTransientSteps));
}

}  // namespace

double meshCellCount(const PotGeometry& pot, const MeshSpec& mesh) { return detail::meshCellCount(pot, mesh); }

void validate(const CaseSpec& c, const std::string& source)
{
    potTable().check(c.pot, source);
    meshTable().check(c.mesh, source);
    flowTable().check(c.flow, source);
    bedTable().check(c.bed, source);
    solverTable().check(c.solver, source);
    checkMesh(c, source);
    checkSuction(c, source);
    checkBed(c, source);
    checkDrag(c, source);
    checkSolver(c, source);
}

}  // namespace sinterbed::foamcase
