// The run recipe's fields: key, unit, range, default and meaning, once each. Lengths are written
// in mm as a plant engineer states them, and are metres in RunRecipe.
#include "run_recipe_fields.hpp"

#include <cstdint>

namespace sinterbed::app {

namespace {

namespace unit = config::unit;
using config::Range;

constexpr double kLength = 5000.0;  // mm: the largest pot, fill height or pour zone

RunRecipeTable makeGranulation()
{
    RunRecipeTable t("granulation", "which blend and granule material, and how the sizes are prepared");
    t.text("blend", &RunRecipe::blend, "base_case", "a name in `granulation/blends/` or a path",
           "the sieve table (a relative path is read beside the recipe)");
    t.text("material", &RunRecipe::material, "base_case_sinter", "a name in `granulation/materials/` or a path",
           "density, Young's modulus, Poisson ratio, friction, rolling resistance, restitution, adhesion, moisture");
    t.number("cut_mm", &RunRecipe::cutSize, unit::millimetre, Range{0, 1e3}, 0.5,
             "truncate the distribution below this size; 0 keeps it whole (it must lie inside the blend's sizes)");
    t.number("coarse_graining", &RunRecipe::coarseGraining, unit::none, Range{1, 100}, 1.0,
             "alpha: particles alpha times larger, their parameters scaled (granulation/README.md)");
    t.choice<std::string>("within_class", &RunRecipe::withinClass,
                          {{"number-log-uniform", "number-log-uniform"}, {"mass-log-uniform", "mass-log-uniform"}},
                          "number-log-uniform",
                          "how sizes spread inside a sieve class: evenly in log d by number (reproduces the "
                          "study's granule count at a plausible porosity) or by mass (2.4 times more fines)");
    t.whole<std::uint64_t>("seed", &RunRecipe::seed, Range{0, 9.0e15}, 1,
                           "random seed of the size sampling and the pour");
    return t;
}

RunRecipeTable makePot()
{
    RunRecipeTable t("pot", "the column the bed is poured into");
    t.number("diameter_mm", &RunRecipe::potDiameter, unit::millimetre, Range{1, kLength}, 70.0,
             "inner diameter of the pot");
    t.number("bed_height_mm", &RunRecipe::bedHeight, unit::millimetre, Range{1, kLength}, 200.0,
             "fill height: the pour stops when the bed reaches it");
    t.number("freeboard_mm", &RunRecipe::freeboard, unit::millimetre, Range{1, kLength}, 100.0,
             "pot height above the fill height, where the pour zone sits at the end (more than "
             "`dem.drop_height_mm`)");
    return t;
}

void addDemLaws(RunRecipeTable& t)
{
    t.choice<std::string>("engine", &RunRecipe::engine, {{"sinterbed", "sinterbed"}, {"lammps", "lammps"}}, "sinterbed",
                          "which engine packs the bed; `lammps` writes the pack as a LAMMPS deck and runs it, with "
                          "only the laws both engines have (docs/user-guide/lammps-engine.md)");
    t.whole<int>("ranks", &RunRecipe::ranks, Range{1, 4096}, 1, "MPI ranks of the LAMMPS pack (`engine = \"lammps\"` only)");
    t.choice<std::string>("normal_law", &RunRecipe::normalLaw,
                          {{"linear-size", "linear-size"}, {"linear-hysteretic", "linear-hysteretic"},
                           {"linear", "linear"}, {"hertz", "hertz"}},
                          "linear-size",
                          "normal contact law: `linear-size` (stiffness E d, as the pot-grate study), "
                          "`linear-hysteretic` (the same spring, elastic-plastic: unloading stiffness K/e^2), "
                          "`linear`, `hertz`");
    t.choice<std::string>("adhesion", &RunRecipe::adhesion,
                          {{"capillary", "capillary"}, {"force-fraction", "force-fraction"}, {"none", "none"}}, "",
                          "`capillary`: water bridges from the material's moisture, granule-granule and "
                          "granule-wall; `force-fraction`: the pot-grate study's F = f m g; `none`",
                          "the material's law");
    t.number("young_modulus_pa", &RunRecipe::youngModulus, unit::pascal, Range{1e3, 1e13}, "the material's",
             "overrides the material's Young's modulus");
    // The material file's bounds: an adhesion up to the smaller particle's weight, acting across a
    // gap (a material without adhesion says adhesion = "none", not a zero range).
    t.number("force_fraction", &RunRecipe::forceFraction, unit::none, Range{0, 1}, "the material's",
             "overrides the adhesion force over the smaller particle's weight (force-fraction adhesion)");
    t.number("adhesion_range_mm", &RunRecipe::adhesionRange, unit::millimetre, Range{0, 100, true, false},
             "the material's", "overrides the gap across which the force-fraction adhesion acts");
    t.number("wall_friction", &RunRecipe::wallFriction, unit::none, Range{0, 10}, "the granules' own",
             "particle-wall Coulomb friction coefficient");
    t.number("rolling_friction", &RunRecipe::rollingFriction, unit::none, Range{0, 10}, "the material's",
             "overrides the material's rolling resistance coefficient; 0: no rolling law");
}

void addDemPour(RunRecipeTable& t)
{
    t.number("pour_rate_kg_s", &RunRecipe::pourRate, unit::kilogramPerSecond, Range{1e-6, 1e3}, 1.5, "pour mass rate");
    t.number("drop_height_mm", &RunRecipe::dropHeight, unit::millimetre, Range{1, kLength}, 80.0,
             "height of the pour zone");
    t.number("settle_time_s", &RunRecipe::settleTime, unit::second, Range{0, 100}, 0.3,
             "settling after the last batch, at least (and at most max(1 s, 4 times this))");
    t.number("settle_fast_mass_fraction", &RunRecipe::settleFastMassFraction, unit::none, Range{0, 0.01}, 0.0,
             "share of the bed's mass allowed above 0.5 m/s when the settle ends: lets free fines of a full "
             "distribution fall on after the bed has stopped");
    t.flag("embed_fines", &RunRecipe::embedFines, true,
           "a fine whose centre a granule 4 times its size has reached joins it (docs/theory); spheres only: "
           "with a [shape] it is off");
    t.number("snapshot_interval_s", &RunRecipe::snapshotInterval, unit::second, Range{0, 100}, 0.0,
             "simulated time between pour snapshots, a ParaView time series in `bed/pour/`; 0: none");
}

RunRecipeTable makeDem()
{
    RunRecipeTable t("dem", "the engine, the contact laws and the pour");
    addDemLaws(t);
    addDemPour(t);
    return t;
}

RunRecipeTable makeFlow()
{
    RunRecipeTable t("flow", "the drive, the drag and the coupling of the air flow");
    t.choice<bool>("drive", &RunRecipe::suction, {{"velocity", false}, {"suction", true}}, false,
                   "`velocity`: the answer is the pressure drop; `suction`: the pot's 1000 mm H2O over 535 mm "
                   "(as a gradient over a shorter bed), the answer is flow and JPU");
    t.number("velocity_m_s", &RunRecipe::velocity, unit::metrePerSecond, Range{1e-6, 100}, 0.68,
             "superficial air velocity (velocity drive only)");
    t.number("suction_mm_h2o", &RunRecipe::suctionPa, unit::millimetreOfWater, Range{1, 1e5},
             "the pot's gradient: 1000 x the bed's height / 535 mm",
             "the suction under the bed (suction drive only)");
    t.number("cell_size_mm", &RunRecipe::cellSize, unit::millimetre, Range{0.1, 1000}, "the flow command's",
             "mesh cell size");
    t.text("drag", &RunRecipe::drag, "", "`Gidaspow`, `Ergun`, `BeetstraVanDerHoefKuipers`, `EisfeldSchnitzlein`",
           "the gas-solid drag law (docs/theory/drag-closures.md), checked by the case generator", "`Gidaspow`");
    t.text("ergun_preset", &RunRecipe::ergunPreset, "", "`ergun` (150, 1.75), `macdonaldSmooth` (180, 1.8), "
           "`macdonaldRough` (180, 4.0)", "Ergun's constants, with `drag = \"Ergun\"` only", "`ergun`");
    t.number("sphericity", &RunRecipe::sphericity, unit::none, Range{0.05, 1}, "1 (spheres)",
             "the granules' sphericity in the drag (surface of the equal-volume sphere over the granule's); what "
             "`calibrate --parameter sphericity` fits");
    t.choice<bool>("coupling", &RunRecipe::twoWay, {{"one-way", false}, {"two-way", true}}, false,
                   "`two-way`: the bed advances under drag and gravity until it is at rest (the compaction of a "
                   "soft bed under the suction), after the flow through the rigid bed as packed");
    t.number("dem_time_per_exchange_s", &RunRecipe::demTimePerExchange, unit::second, Range{1e-6, 1}, "0.01",
             "DEM time between two updates of the drag (two-way only)");
    t.whole<int>("max_exchanges", &RunRecipe::maxExchanges, Range{1, 1e6}, "200",
             "exchanges at most; a bed still moving then is reported as not at rest (two-way only)");
    return t;
}

}  // namespace

const RunRecipeTable& granulationTable()
{
    static const RunRecipeTable t = makeGranulation();
    return t;
}
const RunRecipeTable& potTable()
{
    static const RunRecipeTable t = makePot();
    return t;
}
const RunRecipeTable& demTable()
{
    static const RunRecipeTable t = makeDem();
    return t;
}
const RunRecipeTable& flowTable()
{
    static const RunRecipeTable t = makeFlow();
    return t;
}

std::vector<const RunRecipeTable*> runRecipeTables() { return {&granulationTable(), &potTable(), &demTable(), &flowTable()}; }

}  // namespace sinterbed::app
