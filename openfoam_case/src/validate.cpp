// Checks a pot-grate case specification before anything is written: every
// number finite and within the range the models hold for (limits in
// pot_grate_case.hpp), and a mesh small enough to build.
#include "block_mesh_dict.hpp"
#include "sinterbed/foamcase/pot_grate_case.hpp"
#include "sinterbed/config/message_text.hpp"

#include <fmt/format.h>

#include <cmath>
#include <initializer_list>
#include <stdexcept>

namespace sinterbed::foamcase {

namespace {

// Text values are shown escaped and cut: a terminal escape or a 100 KiB word from the
// recipe must not reach the terminal as it is.
using config::messageText;

[[noreturn]] void reject(const std::string& message) { throw std::invalid_argument(message); }

void positive(const char* field, double v)
{
    if (!(v > 0) || !std::isfinite(v)) reject(fmt::format("{} = {:.10g}: must be a finite number > 0", field, v));
}

void nonNegative(const char* field, double v)
{
    if (!(v >= 0) || !std::isfinite(v)) reject(fmt::format("{} = {:.10g}: must be a finite number >= 0", field, v));
}

// A value in [lo, hi] (unit appended to the numbers; why says what the range is for).
void inRange(const char* field, double v, double lo, double hi, const char* unit, const char* why)
{
    if (!(v >= lo && v <= hi))
        reject(fmt::format("{} = {:.10g}{}: must lie in [{:.10g}, {:.10g}]{} ({})", field, v, unit, lo, hi, unit, why));
}

// A value in (0, hi].
void positiveUpTo(const char* field, double v, double hi, const char* unit, const char* why)
{
    if (!(v > 0 && v <= hi))
        reject(fmt::format("{} = {:.10g}{}: must lie in (0, {:.10g}]{} ({})", field, v, unit, hi, unit, why));
}

// A whole number in [lo, hi].
void countInRange(const char* field, int v, int lo, int hi, const char* why)
{
    if (v < lo || v > hi) reject(fmt::format("{} = {}: must lie in [{}, {}] ({})", field, v, lo, hi, why));
}

// A length in m, reported in m and in the mm the user typed.
void lengthInRange(const char* field, double v, double lo, double hi, const char* why)
{
    if (!(v >= lo && v <= hi))
        reject(fmt::format("{} = {:.10g} m ({:.10g} mm): must lie in [{:.10g}, {:.10g}] m ({})", field, v, v * 1e3, lo, hi, why));
}

void inUnitInterval(const char* field, double v)
{
    if (!(v > 0 && v <= 1)) reject(fmt::format("{} = {:.10g}: must lie in (0, 1]", field, v));
}

void oneOf(const char* field, const std::string& v, std::initializer_list<const char*> allowed)
{
    std::string list;
    for (const char* a : allowed) {
        if (v == a) return;
        list += (list.empty() ? "" : ", ") + std::string(a);
    }
    reject(fmt::format("{} = '{}': allowed values are {}", field, messageText(v), list));
}

void validateGeometry(const CaseSpec& c)
{
    using namespace limits;
    lengthInRange("pot.diameter", c.pot.diameter, minPotDiameter, maxPotDiameter,
                  "a laboratory column to an industrial sinter pot");
    lengthInRange("pot.bed_height", c.pot.bedHeight, minBedHeight, maxBedHeight,
                  "a laboratory column to an industrial sinter pot");
    lengthInRange("pot.freeboard", c.pot.freeboard, 0, maxFreeboard, "free gas above the bed, 0 for none");
    lengthInRange("pot.plenum", c.pot.plenum, 0, maxPlenum, "empty windbox under the grid, 0 for none");
    // 0 is none; a layer thinner than a millimetre is a degenerate block of cells.
    if (c.pot.freeboard > 0 && c.pot.freeboard < minFreeboard)
        reject(fmt::format("pot.freeboard = {:.10g} m ({:.10g} mm): must be 0 (none) or at least {:.10g} mm",
                           c.pot.freeboard, c.pot.freeboard * 1e3, minFreeboard * 1e3));
    if (c.pot.plenum > 0 && c.pot.plenum < minPlenum)
        reject(fmt::format("pot.plenum = {:.10g} m ({:.10g} mm): must be 0 (none) or at least {:.10g} mm",
                           c.pot.plenum, c.pot.plenum * 1e3, minPlenum * 1e3));
}

void validateMesh(const CaseSpec& c)
{
    positive("mesh.cell_size", c.mesh.cellSize);
    nonNegative("mesh.axial_cell_size", c.mesh.axialCellSize);
    if (c.mesh.axialCellSize > c.pot.bedHeight)
        reject(fmt::format("mesh.axial_cell_size = {:.10g} m ({:.10g} mm): must be 0 (the cell size) or at most the "
                           "bed height {:.10g} m, so that the bed has at least one layer of cells",
                           c.mesh.axialCellSize, c.mesh.axialCellSize * 1e3, c.pot.bedHeight));
    if (c.mesh.cellSize > 0.25 * c.pot.diameter)
        reject(fmt::format("mesh.cell_size = {:.10g} m: must be at most a quarter of the pot diameter ({:.10g} m)",
                           c.mesh.cellSize, c.pot.diameter));
    if (!(c.mesh.innerSquare > 0.2 && c.mesh.innerSquare < 0.65))
        reject(fmt::format("mesh.inner_square = {:.10g}: must lie in (0.2, 0.65)", c.mesh.innerSquare));
    if (!(c.mesh.wallGrading >= 0.05 && c.mesh.wallGrading <= 20))
        reject(fmt::format("mesh.wall_grading = {:.10g}: must lie in [0.05, 20]", c.mesh.wallGrading));
    // Before any int is made of a cell count: a tiny cell size overflows them.
    const double cells = meshCellCount(c.pot, c.mesh);
    if (!(cells <= limits::maxCells)) {
        const double dz = c.mesh.axialCellSize > 0 ? c.mesh.axialCellSize : c.mesh.cellSize;
        reject(fmt::format("mesh.cell_size = {:.10g} m ({:.10g} mm), axial {:.10g} m: the {:.4g} m x {:.4g} m pot would have {:.3g} cells, "
                           "more than the limit of {:.3g} (about 1 kB of memory each); use larger cells",
                           c.mesh.cellSize, c.mesh.cellSize * 1e3, dz, c.pot.diameter,
                           c.pot.plenum + c.pot.bedHeight + c.pot.freeboard, cells, limits::maxCells));
    }
}

void validateFlow(const CaseSpec& c)
{
    using namespace limits;
    // Checked whatever the drive: a value the recipe holds is a value the user meant.
    positiveUpTo("flow.superficial_velocity", c.flow.superficialVelocity, maxSuperficialVelocity, " m/s",
                 "the solver is incompressible: the interstitial gas must stay far below the speed of sound");
    inRange("flow.temperature", c.flow.temperature, minTemperature, maxTemperature, " K",
            "the range in which Sutherland's law gives air's viscosity within 2 %");
    inRange("flow.ambient_pressure", c.flow.ambientPressure, minAmbientPressure, maxAmbientPressure, " Pa",
            "air as an ideal gas");
    if (c.flow.drive == Drive::Suction) {
        positive("flow.suction", c.flow.suction);
        if (c.flow.suction >= c.flow.ambientPressure)
            reject(fmt::format("flow.suction = {:.10g} Pa: must be below the ambient pressure {:.10g} Pa", c.flow.suction,
                               c.flow.ambientPressure));
        positiveUpTo("flow.suction", c.flow.suction, maxSuctionFraction * c.flow.ambientPressure, " Pa",
                "at most half the ambient pressure: the solver's one gas density, at the mean bed pressure, "
                "holds only while the density changes little through the bed");
    }
    oneOf("flow.density", c.flow.density, {"meanBedPressure", "constant"});
    inRange("flow.rho", c.flow.rho, minConstantDensity, maxConstantDensity, " kg/m3",
            "gas density with flow.density constant: thin hot air to a dense gas");
    positiveUpTo("flow.effective_viscosity_factor", c.flow.effectiveViscosityFactor, maxEffectiveViscosityFactor, "",
            "Brinkman's mu_eff/mu");
}

void validateDrag(const CaseSpec& c)
{
    const FlowSpec& f = c.flow;
    oneOf("flow.drag", f.drag, {"Gidaspow", "Ergun", "BeetstraVanDerHoefKuipers", "EisfeldSchnitzlein"});
    const bool ergunConstants = !f.ergunPreset.empty() || f.ergunA || f.ergunB;
    if (f.drag != "Ergun" && ergunConstants)
        reject(fmt::format("flow.ergun_preset / flow.ergun_A / flow.ergun_B: Ergun's constants apply with "
                           "flow.drag = 'Ergun' only, not with flow.drag = '{}'", messageText(f.drag)));
    if (f.drag == "Ergun") {
        if (!f.ergunPreset.empty()) oneOf("flow.ergun_preset", f.ergunPreset, {"ergun", "macdonaldSmooth", "macdonaldRough"});
        if (!f.ergunPreset.empty() && (f.ergunA || f.ergunB))
            reject(fmt::format("flow.ergun_preset = '{}' and flow.ergun_A/ergun_B given together: give either a preset "
                               "(ergun, macdonaldSmooth, macdonaldRough) or both A and B, not both", messageText(f.ergunPreset)));
        if (bool(f.ergunA) != bool(f.ergunB))
            reject(fmt::format("flow.{} given without flow.{}: Ergun's constants need both A and B (or a preset)",
                               f.ergunA ? "ergun_A" : "ergun_B", f.ergunA ? "ergun_B" : "ergun_A"));
        if (f.ergunA) positive("flow.ergun_A", *f.ergunA);
        if (f.ergunB) nonNegative("flow.ergun_B", *f.ergunB);
    }
    if (c.bed.switching != "sharp" && f.drag != "Gidaspow")
        reject(fmt::format("bed.switching = '{}': the switch at alpha = 0.8 belongs to flow.drag = 'Gidaspow', "
                           "and flow.drag is '{}'", messageText(c.bed.switching), messageText(f.drag)));
    // The wall's loosening is in Eisfeld and Schnitzlein's correlation for the whole bed.
    if (f.drag == "EisfeldSchnitzlein" && c.bed.radialProfile != "none")
        reject(fmt::format("bed.radial_profile = '{}' with flow.drag = 'EisfeldSchnitzlein': that law already "
                           "holds the wall's effect on the whole bed, so the wall would count twice; use "
                           "radial_profile 'none'", messageText(c.bed.radialProfile)));
}

void validateBed(const CaseSpec& c)
{
    oneOf("bed.source", c.bed.source, {"prescribed", "fields", "registry"});
    inUnitInterval("bed.porosity", c.bed.porosity);
    positive("bed.particle_diameter", c.bed.particleDiameter);
    if (c.bed.particleDiameter >= c.pot.diameter)
        reject(fmt::format("bed.particle_diameter = {:.10g} m: must be smaller than the pot diameter {:.10g} m",
                           c.bed.particleDiameter, c.pot.diameter));
    lengthInRange("bed.particle_diameter", c.bed.particleDiameter, limits::minParticleDiameter, c.pot.diameter,
                  "a micrometre to the pot diameter");
    inUnitInterval("bed.sphericity", c.bed.sphericity);
    oneOf("bed.radial_profile", c.bed.radialProfile, {"none", "exponential"});
    inUnitInterval("bed.wall_porosity", c.bed.wallPorosity);
    lengthInRange("bed.decay_length", c.bed.decayLength, limits::minDecayLength, 0.5 * c.pot.diameter,
                  "a micrometre to the pot's radius");
    oneOf("bed.end_cells", c.bed.endCells, {"layered", "cellMean"});
    oneOf("bed.switching", c.bed.switching, {"sharp", "blended"});
    if (c.bed.source == "registry" && c.bed.bedFile.empty())
        reject("bed.bed_file: required with bed.source = 'registry' (the DEM bed, HDF5)");
    oneOf("bed.coupling", c.bed.coupling, {"one-way", "two-way"});
    if (c.bed.coupling == "two-way" && c.bed.source != "registry")
        reject(fmt::format("bed.coupling = 'two-way' needs a DEM bed (bed.source = 'registry', --bed-file), "
                           "not bed.source = '{}'", messageText(c.bed.source)));
    // The two-way settings are checked with one-way coupling too: a recipe that holds an impossible
    // value is wrong whether or not this run reads it.
    constexpr int maxInt = 2147483647;
    countInRange("bed.coupling_interval", c.bed.couplingInterval, 1, maxInt, "solver iterations between exchanges");
    countInRange("bed.coupling_start", c.bed.couplingStart, 0, maxInt, "solver iterations before the first exchange");
    countInRange("bed.max_exchanges", c.bed.maxExchanges, 1, maxInt, "exchanges at most");
    positiveUpTo("bed.dem_time_per_exchange", c.bed.demTimePerExchange, limits::maxDemTimePerExchange, " s",
                 "DEM time per exchange, a fraction of a pour's settling");
    inRange("bed.settled_displacement", c.bed.settledDisplacement, 0, limits::maxSettledDisplacement, "",
            "mean particle diameters per exchange below which the bed is settled");
    inRange("bed.smoothing_width", c.bed.smoothingWidth, 0, limits::maxSmoothingWidth, "",
            "the smoothing kernel's width in mean particle diameters");
    if (c.bed.samplesPerParticle < 8 || c.bed.samplesPerParticle > 4096)
        reject(fmt::format("bed.samples_per_particle = {}: must lie in [8, 4096]", c.bed.samplesPerParticle));
}

void validateSolver(const CaseSpec& c)
{
    if (c.solver.maxIterations < 1)
        reject(fmt::format("solver.max_iterations = {}: must be >= 1", c.solver.maxIterations));
    inRange("solver.pressure_drop_tolerance", c.solver.pressureDropTolerance, 0, limits::maxTolerance, "",
            "relative change of the pressure drop over the window");
    if (c.solver.pressureDropWindow < 1)
        reject(fmt::format("solver.pressure_drop_window = {}: must be >= 1", c.solver.pressureDropWindow));
    inRange("solver.residual_tolerance", c.solver.residualTolerance, 0, limits::maxTolerance, "",
            "initial residual, relative");
    if (c.solver.writeInterval < 1)
        reject(fmt::format("solver.write_interval = {}: must be >= 1", c.solver.writeInterval));
    // Checked for the steady solver too: the recipe's values must be possible whether or not they are read.
    positiveUpTo("solver.end_time", c.solver.transientEndTime, limits::maxEndTime, " s", "transient flow time");
    inRange("solver.delta_t", c.solver.transientDeltaT, limits::minDeltaT, limits::maxDeltaT, " s",
            "the transient time step");
    if (c.solver.transientDeltaT > c.solver.transientEndTime)
        reject(fmt::format("solver.delta_t = {:.10g} s: must be at most solver.end_time = {:.10g} s",
                           c.solver.transientDeltaT, c.solver.transientEndTime));
    if (!c.solver.steady && !(c.solver.transientEndTime / c.solver.transientDeltaT <= limits::maxTransientSteps))
        reject(fmt::format("solver.end_time = {:.10g} s with solver.delta_t = {:.10g} s: {:.3g} time steps, more than the "
                           "limit of {:.3g}",
                           c.solver.transientEndTime, c.solver.transientDeltaT,
                           c.solver.transientEndTime / c.solver.transientDeltaT, limits::maxTransientSteps));
    if (c.solver.np < 1 || c.solver.np > 1024)
        reject(fmt::format("solver.np = {}: must lie in [1, 1024]", c.solver.np));
}

}  // namespace

double meshCellCount(const PotGeometry& pot, const MeshSpec& mesh) { return detail::meshCellCount(pot, mesh); }

void validate(const CaseSpec& c)
{
    validateGeometry(c);
    validateMesh(c);
    validateFlow(c);
    validateBed(c);
    validateDrag(c);
    validateSolver(c);
}

}  // namespace sinterbed::foamcase
