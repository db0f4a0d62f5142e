// The case recipe's fields: key, unit, range, default and meaning, once each, with why each
// range is what it is. Lengths are written in mm and the suction in mm H2O, as a pot-grate
// operator states them; the specs hold SI. Rules between fields are in validate.cpp.
#include "sinterbed/foamcase/case_fields.hpp"

#include <limits>

namespace sinterbed::foamcase {

namespace {

namespace unit = config::unit;
using config::Range;

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr Range kPositive{0, kInf, true, true};
constexpr Range kNonNegative{0, kInf, false, true};
// A count an int holds, rounded down to a bound the messages print exactly.
constexpr double kMaxCount = 1e9;
// A laboratory column to an industrial sinter pot.
constexpr double kMaxPot = 5000.0;  // mm
// A freeboard or plenum is 0 (none) or at least 1 mm: a thinner layer makes a block of cells far
// flatter than it is wide, which blockMesh builds but no solver resolves.
constexpr Range kLayer{1, kMaxPot, false, false, true};
// Relative convergence tolerances: a change larger than the value itself is no criterion.
constexpr Range kTolerance{0, 1};

config::FieldTable<PotGeometry> makePot()
{
    config::FieldTable<PotGeometry> t("pot", "the cylindrical pot: grid to bed top, free gas above, windbox below");
    // The pot-grate test's pot: 140 mm wide, a 535 mm bed (potGrateTest), a 30 mm freeboard.
    t.number("diameter_mm", &PotGeometry::diameter, unit::millimetre, Range{10, kMaxPot}, 140.0,
             "inner diameter of the pot");
    t.number("bed_height_mm", &PotGeometry::bedHeight, unit::millimetre, Range{10, kMaxPot}, 535.0,
             "bed height, grid to bed top");
    t.number("freeboard_mm", &PotGeometry::freeboard, unit::millimetre, kLayer, 30.0, "free gas above the bed; 0: none");
    t.number("plenum_mm", &PotGeometry::plenum, unit::millimetre, kLayer, 0.0,
             "empty windbox under the grid; 0: none");
    return t;
}

config::FieldTable<MeshSpec> makeMesh()
{
    config::FieldTable<MeshSpec> t("mesh", "the O-grid blockMesh builds");
    // At most a quarter of the pot's diameter, and at most limits::maxCells cells (validate.cpp).
    t.number("cell_size_mm", &MeshSpec::cellSize, unit::millimetre, kPositive, 5.0,
             "target cell edge in the cross-section (at most a quarter of the pot diameter; at most 2e7 cells)");
    t.number("axial_cell_size_mm", &MeshSpec::axialCellSize, unit::millimetre, kNonNegative, 0.0,
             "axial cell edge, at most the bed height; 0: the cell size");
    // Outside it the O-grid's corner cells degenerate.
    t.number("inner_square", &MeshSpec::innerSquare, unit::none, Range{0.2, 0.65, true, true}, 0.45,
             "half-width of the O-grid's inner square over the pot's radius");
    t.number("wall_grading", &MeshSpec::wallGrading, unit::none, Range{0.05, 20}, 1.0,
             "radial size of the wall cell over the innermost cell of the outer ring");
    return t;
}

void addGas(config::FieldTable<FlowSpec>& t)
{
    t.choice<Drive>("drive", &FlowSpec::drive, {{"velocity", Drive::Velocity}, {"suction", Drive::Suction}},
                    Drive::Velocity,
                    "`velocity`: the answer is the pressure drop; `suction`: the answer is the flow and the JPU");
    // The flow is incompressible: the interstitial velocity stays far below the speed of sound
    // (Mach 0.3 is ~100 m/s; a porosity of 0.3 turns 30 m/s superficial into 100 m/s).
    t.number("velocity_m_s", &FlowSpec::superficialVelocity, unit::metrePerSecond, Range{0, 30, true}, 0.68,
             "superficial air velocity into the top, downwards (velocity drive; checked under either drive)");
    // Below half the ambient pressure (validate.cpp): the gas has one density, at the mean bed
    // pressure, which holds only while the density changes little through the bed.
    t.number("suction_mm_h2o", &FlowSpec::suction, unit::millimetreOfWater, kPositive, 1000.0,
             "suction below ambient at the outlet (suction drive), at most half the ambient pressure; 1000: "
             "the pot-grate test's");
    // Sutherland's law (air_properties.hpp) is within 2 % of air's viscosity from 170 K to 1900 K.
    t.number("temperature_k", &FlowSpec::temperature, unit::kelvin, Range{170, 1900}, 293.15, "air temperature");
    // Air as an ideal gas: a tenth of an atmosphere to ten atmospheres.
    t.number("ambient_pressure_pa", &FlowSpec::ambientPressure, unit::pascal, Range{1e4, 1e6}, 101325.0,
             "ambient pressure at the pot's mouth");
    t.choice<std::string>("density_model", &FlowSpec::density,
                          {{"meanBedPressure", "meanBedPressure"}, {"constant", "constant"}}, "meanBedPressure",
                          "`meanBedPressure`: the ideal gas at the mean bed pressure; `constant`: `density_kg_m3`");
    // Air from a tenth of an atmosphere at 1900 K (0.018 kg/m3) to a dense gas; outside it the
    // gas is no gas the drag laws were fitted for.
    t.number("density_kg_m3", &FlowSpec::rho, unit::kilogramPerCubicMetre, Range{0.01, 100}, 1.2,
             "the gas density with `density_model = \"constant\"`");
    t.number("effective_viscosity_factor", &FlowSpec::effectiveViscosityFactor, unit::none, Range{0, 100, true}, 1.0,
             "Brinkman's mu_eff / mu (wall shear)");
}

void addDrag(config::FieldTable<FlowSpec>& t)
{
    t.choice<std::string>("drag", &FlowSpec::drag,
                          {{"Gidaspow", "Gidaspow"}, {"Ergun", "Ergun"},
                           {"BeetstraVanDerHoefKuipers", "BeetstraVanDerHoefKuipers"},
                           {"EisfeldSchnitzlein", "EisfeldSchnitzlein"}},
                          "Gidaspow", "the gas-solid drag law (docs/theory/drag-closures.md)");
    t.choice<std::string>("ergun_preset", &FlowSpec::ergunPreset,
                          {{"ergun", "ergun"}, {"macdonaldSmooth", "macdonaldSmooth"}, {"macdonaldRough", "macdonaldRough"}},
                          "", "Ergun's constants (`drag = \"Ergun\"` only): `ergun` (150, 1.75), `macdonaldSmooth` "
                          "(180, 1.8), `macdonaldRough` (180, 4.0); or `ergun_A` and `ergun_B`",
                          "`ergun`, without `ergun_A` and `ergun_B`");
    t.number("ergun_A", &FlowSpec::ergunA, unit::none, kPositive, "the preset's",
             "Ergun's viscous constant (`drag = \"Ergun\"`, with `ergun_B`, instead of a preset)");
    t.number("ergun_B", &FlowSpec::ergunB, unit::none, kNonNegative, "the preset's",
             "Ergun's inertial constant (`drag = \"Ergun\"`, with `ergun_A`, instead of a preset)");
}

config::FieldTable<FlowSpec> makeFlow()
{
    config::FieldTable<FlowSpec> t("flow", "the drive, the gas and the drag law");
    addGas(t);
    addDrag(t);
    return t;
}

void addBedFields(config::FieldTable<BedSpec>& t)
{
    t.choice<std::string>("source", &BedSpec::source,
                          {{"prescribed", "prescribed"}, {"fields", "fields"}, {"registry", "registry"}}, "prescribed",
                          "where the bed fields come from: `prescribed` (this table), `fields` (the 0/ folder), "
                          "`registry` (the DEM bed `bed_file`, mapped by the coupling function object)");
    t.number("porosity", &BedSpec::porosity, unit::none, Range{0, 1, true}, 0.40, "bed porosity (fluid fraction)");
    // A micrometre to the widest pot; smaller than this pot's diameter (validate.cpp).
    t.number("particle_diameter_mm", &BedSpec::particleDiameter, unit::millimetre, Range{0.001, kMaxPot}, 3.0,
             "Sauter-mean particle diameter, smaller than the pot's");
    t.number("sphericity", &BedSpec::sphericity, unit::none, Range{0, 1, true}, 1.0, "particle sphericity");
    t.choice<std::string>("radial_profile", &BedSpec::radialProfile, {{"none", "none"}, {"exponential", "exponential"}},
                          "none", "`exponential`: a bed looser near the wall (`wall_porosity`, `decay_length_mm`)");
    t.number("wall_porosity", &BedSpec::wallPorosity, unit::none, Range{0, 1, true}, 1.0,
             "porosity at the wall (exponential profile)");
    // A micrometre (the smallest particle) to the pot's radius, beyond which the whole bed is
    // "wall" (validate.cpp: this pot's radius).
    t.number("decay_length_mm", &BedSpec::decayLength, unit::millimetre, Range{0.001, 0.5 * kMaxPot}, 1.5,
             "e-folding length of the wall profile, at most the pot's radius");
    t.choice<std::string>("end_cells", &BedSpec::endCells, {{"layered", "layered"}, {"cellMean", "cellMean"}},
                          "layered", "the drag in cells cut by a bed end");
    t.choice<std::string>("switching", &BedSpec::switching, {{"sharp", "sharp"}, {"blended", "blended"}}, "sharp",
                          "Gidaspow's switch at a fluid fraction of 0.8 (`drag = \"Gidaspow\"` only)");
}

void addCoupling(config::FieldTable<BedSpec>& t)
{
    t.text("bed_file", &BedSpec::bedFile, "", "a path to an HDF5 bed of `sinterbed pack`",
           "the DEM bed, relative to the recipe's folder; required with `source = \"registry\"`; the case gets a copy",
           "none");
    // Wider than 100 mean diameters it spreads one particle's volume across the widest pot's section.
    t.number("smoothing_width", &BedSpec::smoothingWidth, unit::none, Range{0, 100}, 1.0,
             "porosity smoothing kernel width, in mean particle diameters");
    t.whole<int>("samples_per_particle", &BedSpec::samplesPerParticle, Range{8, 4096}, 64,
                 "sub-particle samples for the volume fraction");
    t.choice<std::string>("coupling", &BedSpec::coupling, {{"one-way", "one-way"}, {"two-way", "two-way"}}, "one-way",
                          "`two-way`: the DEM advances under the drag (`source = \"registry\"` only)");
    // The two-way settings are checked with one-way coupling too: a recipe that holds an
    // impossible value is wrong whether or not this run reads it.
    t.text("checkpoint_file", &BedSpec::checkpointFile, "", "a path to the packer's HDF5 checkpoint",
           "the packer's checkpoint the two-way coupling restarts the DEM from, relative to the recipe's folder",
           "`checkpoint.h5` beside `bed_file`");
    t.whole<int>("coupling_start", &BedSpec::couplingStart, Range{0, kMaxCount}, 50,
                 "two-way: solver iterations before the first exchange");
    t.whole<int>("coupling_interval", &BedSpec::couplingInterval, Range{1, kMaxCount}, 10,
                 "two-way: solver iterations between exchanges");
    // A fraction of a pour's settling (seconds).
    t.number("dem_time_per_exchange_s", &BedSpec::demTimePerExchange, unit::second, Range{0, 10, true}, 0.01,
             "two-way: DEM time per exchange");
    // A settled bed moves less than a diameter per exchange.
    t.number("settled_displacement", &BedSpec::settledDisplacement, unit::none, Range{0, 1}, 1e-3,
             "two-way: mean particle diameters per exchange below which the bed is settled");
    t.whole<int>("max_exchanges", &BedSpec::maxExchanges, Range{1, kMaxCount}, 200,
                 "two-way: exchanges at most, then the bed is left as it is");
}

config::FieldTable<BedSpec> makeBed()
{
    config::FieldTable<BedSpec> t("bed", "the bed's porosity and particles, or the DEM bed they come from");
    addBedFields(t);
    addCoupling(t);
    return t;
}

config::FieldTable<SolverSpec> makeSolver()
{
    config::FieldTable<SolverSpec> t("solver", "steady or transient, convergence, output, ranks");
    t.flag("steady", &SolverSpec::steady, true, "`false`: transient (PIMPLE) instead of steady (SIMPLE)");
    t.whole<int>("max_iterations", &SolverSpec::maxIterations, Range{1, kMaxCount}, 3000,
                 "steady: pseudo-time steps at most");
    t.number("pressure_drop_tolerance", &SolverSpec::pressureDropTolerance, unit::none, kTolerance, 1e-4,
             "converged below this relative change of the bed pressure drop over the window");
    t.whole<int>("pressure_drop_window", &SolverSpec::pressureDropWindow, Range{1, kMaxCount}, 50,
                 "iterations the pressure drop's change is taken over");
    t.number("residual_tolerance", &SolverSpec::residualTolerance, unit::none, kTolerance, 1e-5,
             "converged below this initial residual, relative");
    t.whole<int>("write_interval", &SolverSpec::writeInterval, Range{1, kMaxCount}, 500,
                 "iterations (or time steps) between writes");
    // Checked for the steady solver too. An hour of flow at most: longer than a whole sinter-pot run.
    t.number("end_time_s", &SolverSpec::transientEndTime, unit::second, Range{0, 3600, true}, 0.5,
             "transient: flow time simulated");
    // 1 ns (a thousandth of the 1 us a Courant number of 1 needs at 100 m/s in 0.1 mm cells) to 1 s;
    // at most end_time_s, and at most 1e7 steps (validate.cpp).
    t.number("delta_t_s", &SolverSpec::transientDeltaT, unit::second, Range{1e-9, 1}, 1e-3,
             "transient: time step, at most `end_time_s` and at most 1e7 steps");
    t.whole<int>("np", &SolverSpec::np, Range{1, 1024}, 1, "MPI ranks (decomposePar, method `simple`)");
    return t;
}

}  // namespace

const config::FieldTable<PotGeometry>& potTable()
{
    static const config::FieldTable<PotGeometry> t = makePot();
    return t;
}
const config::FieldTable<MeshSpec>& meshTable()
{
    static const config::FieldTable<MeshSpec> t = makeMesh();
    return t;
}
const config::FieldTable<FlowSpec>& flowTable()
{
    static const config::FieldTable<FlowSpec> t = makeFlow();
    return t;
}
const config::FieldTable<BedSpec>& bedTable()
{
    static const config::FieldTable<BedSpec> t = makeBed();
    return t;
}
const config::FieldTable<SolverSpec>& solverTable()
{
    static const config::FieldTable<SolverSpec> t = makeSolver();
    return t;
}

std::vector<std::vector<config::FieldDoc>> caseRecipeDocs()
{
    return {potTable().docs(), meshTable().docs(), flowTable().docs(), bedTable().docs(), solverTable().docs()};
}

const std::vector<RenamedKey>& caseRecipeRenamedKeys()
{
    // Every key names its unit, as the run recipe's do; `density` was the model's word beside
    // the density's number, so the word is now `density_model`.
    static const std::vector<RenamedKey> renamed = {
        {"flow", "superficial_velocity", "velocity_m_s"},
        {"flow", "suction_mmH2O", "suction_mm_h2o"},
        {"flow", "temperature_K", "temperature_k"},
        {"flow", "ambient_pressure_Pa", "ambient_pressure_pa"},
        {"flow", "density", "density_model"},
        {"flow", "rho", "density_kg_m3"},
        {"bed", "dem_time_per_exchange", "dem_time_per_exchange_s"},
        {"solver", "end_time", "end_time_s"},
        {"solver", "delta_t", "delta_t_s"},
    };
    return renamed;
}

PotGeometry::PotGeometry() { potTable().applyDefaults(*this); }
MeshSpec::MeshSpec() { meshTable().applyDefaults(*this); }
FlowSpec::FlowSpec() { flowTable().applyDefaults(*this); }
BedSpec::BedSpec() { bedTable().applyDefaults(*this); }
SolverSpec::SolverSpec() { solverTable().applyDefaults(*this); }

}  // namespace sinterbed::foamcase
