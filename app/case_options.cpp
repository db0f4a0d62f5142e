#include "case_options.hpp"

#include "app_paths.hpp"

#include "sinterbed/cfd/particle_bed.hpp"

#include <fmt/format.h>

#include <cmath>


void CaseOptions::addTo(CLI::App& cmd)
{
    cmd.add_option("recipe", recipe, "case recipe (TOML); defaults are the embedded 140 x 535 mm pot")
        ->check(CLI::ExistingFile);
    cmd.add_option("-o,--output", outDir, "case folder to write")->capture_default_str();
    cmd.add_option("--drive", drive, "velocity (answer: pressure drop) or suction (answer: flow, JPU)")
        ->check(CLI::IsMember({"velocity", "suction"}));
    cmd.add_option("--velocity", velocity, "superficial air velocity, m/s (velocity drive)");
    cmd.add_option("--suction-mmH2O", suctionMmH2O, "suction under the bed, mm H2O (suction drive)");
    cmd.add_option("--diameter-mm", diameterMm, "pot inner diameter, mm");
    cmd.add_option("--bed-height-mm", bedHeightMm, "bed height, mm");
    cmd.add_option("--freeboard-mm", freeboardMm, "free gas above the bed, mm");
    cmd.add_option("--plenum-mm", plenumMm, "empty windbox under the grid, mm (0: none)");
    cmd.add_option("--cell-size-mm", cellSizeMm, "mesh cell size, mm");
    cmd.add_option("--axial-cell-size-mm", axialCellSizeMm, "axial cell size, mm (default: cell size)");
    cmd.add_option("--wall-grading", wallGrading, "radial size of the wall cell over the innermost ring cell");
    cmd.add_option("--source", source, "bed fields: prescribed, fields or registry");
    cmd.add_option("--porosity", porosity, "bed porosity (fluid fraction), (0, 1]");
    cmd.add_option("--particle-diameter-mm", particleDiameterMm, "Sauter-mean particle diameter, mm");
    cmd.add_option("--sphericity", sphericity, "particle sphericity, (0, 1]");
    cmd.add_option("--radial-profile", radialProfile, "none or exponential (looser near the wall)");
    cmd.add_option("--wall-porosity", wallPorosity, "porosity at the wall (exponential profile)");
    cmd.add_option("--decay-length-mm", decayLengthMm, "e-folding length of the wall profile, mm");
    cmd.add_option("--end-cells", endCells, "drag in cells cut by a bed end: layered or cellMean");
    cmd.add_option("--switching", switching, "Gidaspow switch at alpha = 0.8: sharp or blended");
    cmd.add_option("--drag", drag, "drag law: Gidaspow, Ergun, BeetstraVanDerHoefKuipers or EisfeldSchnitzlein "
                   "(default Gidaspow)");
    cmd.add_option("--ergun-preset", ergunPreset, "Ergun's constants (--drag Ergun): ergun (150, 1.75), "
                   "macdonaldSmooth (180, 1.8) or macdonaldRough (180, 4.0)");
    cmd.add_option("--ergun-A", ergunA, "Ergun's viscous constant A (--drag Ergun, with --ergun-B)");
    cmd.add_option("--ergun-B", ergunB, "Ergun's inertial constant B (--drag Ergun, with --ergun-A)");
    cmd.add_option("--bed-file", bedFile, "DEM bed (HDF5 from sinterbed pack): copied into the case "
                   "(constant/bed.h5) and mapped by the coupling function object; sets the bed height to the "
                   "DEM bed's")->check(CLI::ExistingFile);
    cmd.add_option("--smoothing-width", smoothingWidth, "porosity smoothing kernel width, mean diameters");
    cmd.add_option("--samples-per-particle", samplesPerParticle, "sub-particle samples for the volume fraction");
    cmd.add_option("--coupling", coupling, "one-way (rigid bed) or two-way (the DEM advances under the drag)")
        ->check(CLI::IsMember({"one-way", "two-way"}));
    cmd.add_option("--dem-time-per-exchange", demTimePerExchange, "two-way: s of DEM time per exchange");
    cmd.add_option("--coupling-interval", couplingInterval, "two-way: solver iterations between exchanges");
    cmd.add_option("--max-exchanges", maxExchanges, "two-way: exchanges at most, then the bed is left as it is");
    cmd.add_option("--density", density, "gas density: meanBedPressure or constant");
    cmd.add_option("--temperature-K", temperature, "air temperature, K");
    cmd.add_option("--np", np, "number of MPI ranks (decomposePar + mpirun)");
    cmd.add_option("--max-iterations", maxIterations, "steady iterations at most");
    cmd.add_option("--tolerance", tolerance, "relative change of the bed pressure drop over the window");
    cmd.add_flag("--transient", transient, "transient (PIMPLE) instead of steady (SIMPLE)");
}

namespace {

using sinterbed::foamcase::CaseSpec;

constexpr double mm = 1e-3;

void overridePotAndMesh(const CaseOptions& o, CaseSpec& c)
{
    if (o.diameterMm) c.pot.diameter = mm * *o.diameterMm;
    if (o.bedHeightMm) c.pot.bedHeight = mm * *o.bedHeightMm;
    if (o.freeboardMm) c.pot.freeboard = mm * *o.freeboardMm;
    if (o.plenumMm) c.pot.plenum = mm * *o.plenumMm;
    if (o.cellSizeMm) c.mesh.cellSize = mm * *o.cellSizeMm;
    if (o.axialCellSizeMm) c.mesh.axialCellSize = mm * *o.axialCellSizeMm;
    if (o.wallGrading) c.mesh.wallGrading = *o.wallGrading;
}

void overrideBed(const CaseOptions& o, CaseSpec& c)
{
    if (o.source) c.bed.source = *o.source;
    if (o.porosity) c.bed.porosity = *o.porosity;
    if (o.particleDiameterMm) c.bed.particleDiameter = mm * *o.particleDiameterMm;
    if (o.sphericity) c.bed.sphericity = *o.sphericity;
    if (o.radialProfile) c.bed.radialProfile = *o.radialProfile;
    if (o.wallPorosity) c.bed.wallPorosity = *o.wallPorosity;
    if (o.decayLengthMm) c.bed.decayLength = mm * *o.decayLengthMm;
    if (o.endCells) c.bed.endCells = *o.endCells;
    if (o.switching) c.bed.switching = *o.switching;
    if (o.smoothingWidth) c.bed.smoothingWidth = *o.smoothingWidth;
    if (o.samplesPerParticle) c.bed.samplesPerParticle = *o.samplesPerParticle;
    if (o.coupling) c.bed.coupling = *o.coupling;
    if (o.demTimePerExchange) c.bed.demTimePerExchange = *o.demTimePerExchange;
    if (o.couplingInterval) c.bed.couplingInterval = *o.couplingInterval;
    if (o.maxExchanges) c.bed.maxExchanges = *o.maxExchanges;
}

void overrideFlowAndSolver(const CaseOptions& o, CaseSpec& c)
{
    using sinterbed::foamcase::Drive;
    if (o.drive) c.flow.drive = *o.drive == "suction" ? Drive::Suction : Drive::Velocity;
    if (o.velocity) c.flow.superficialVelocity = *o.velocity;
    if (o.suctionMmH2O) c.flow.suction = 9.80665 * *o.suctionMmH2O;
    if (o.drag) c.flow.drag = *o.drag;
    if (o.ergunPreset) c.flow.ergunPreset = *o.ergunPreset;
    if (o.ergunA) c.flow.ergunA = *o.ergunA;
    if (o.ergunB) c.flow.ergunB = *o.ergunB;
    if (o.density) c.flow.density = *o.density;
    if (o.temperature) c.flow.temperature = *o.temperature;
    if (o.np) c.solver.np = *o.np;
    if (o.maxIterations) c.solver.maxIterations = *o.maxIterations;
    if (o.tolerance) c.solver.pressureDropTolerance = *o.tolerance;
    if (o.transient) c.solver.steady = false;
}

// Every particle of the DEM bed in FILE inside the case's pot; returns their Sauter mean diameter
// (sum d^3 / sum d^2: the bed's volume over its surface, as the drag takes it).
double sauterDiameterInPot(const sinterbed::coupling::ParticleBed& bed, const std::string& file, double potDiameter)
{
    for (std::size_t i = 0; i < bed.radius.size(); ++i) {
        const auto& x = bed.position[i];
        // The bed's reader checks the pot the bed was packed in; this case's pot (--diameter-mm
        // or the case recipe) may be narrower, and a particle as wide as it blocks the pot.
        if (!(2 * bed.radius[i] < potDiameter))
            throw std::invalid_argument(fmt::format(
                "--bed-file {}: particle {} has diameter {:.6g} mm, not smaller than the case's pot "
                "diameter {:.6g} mm (the bed was packed in another pot?)",
                file, i, 2e3 * bed.radius[i], 1e3 * potDiameter));
        // Soft contacts press particles into the wall (a soft fine granule under coarse
        // ones by half its radius and more): only a centre outside the pot is refused;
        // the mapping moves samples beyond the wall back inside (no solid volume lost).
        if (std::hypot(x[0], x[1]) > 0.5 * potDiameter)
            throw std::invalid_argument(fmt::format(
                "--bed-file: particle {} (radius {} m) at r = {} m does not fit the pot of diameter {} m",
                i, bed.radius[i], std::hypot(x[0], x[1]), potDiameter));
    }
    return bed.sauterDiameter();
}

// With a DEM bed the porosity, the particle size and the wall's loosening come from its
// particles cell by cell: an option that would set them would be silently ignored.
void refuseBedOptions(const CaseOptions& o, const std::string& file)
{
    const std::pair<const char*, bool> given[] = {
        {"--porosity", bool(o.porosity)},
        {"--particle-diameter-mm", bool(o.particleDiameterMm)},
        {"--radial-profile", bool(o.radialProfile)},
        {"--wall-porosity", bool(o.wallPorosity)},
        {"--decay-length-mm", bool(o.decayLengthMm)},
        {"--source", o.source && *o.source != "registry"}};
    for (const auto& [option, isGiven] : given)
        if (isGiven)
            throw std::invalid_argument(fmt::format(
                "{}: the DEM bed in {} gives the bed's porosity and particle sizes cell by cell (the wall's "
                "loosening included); leave {} out, or leave --bed-file out for a prescribed bed",
                option, file, option));
}

// The case's pot is the one the bed was packed in: a wider one lets the air pass around the bed.
void takeBedPot(const CaseOptions& o, const std::string& file, double bedPot, CaseSpec& c)
{
    if (!o.diameterMm && o.recipe.empty()) {
        c.pot.diameter = bedPot;
        return;
    }
    if (std::abs(c.pot.diameter - bedPot) > 1e-6 * bedPot)
        throw std::invalid_argument(fmt::format(
            "{} {:.6g} mm: the DEM bed in {} was packed in a {:.6g} mm pot, and the case's pot must be the "
            "bed's (a wider one lets the air pass around the bed); give --diameter-mm {:.6g}",
            o.diameterMm ? "--diameter-mm" : "pot.diameter_mm of the case recipe", 1e3 * c.pot.diameter, file,
            1e3 * bedPot, 1e3 * bedPot));
}

// A DEM bed (--bed-file): the mesh gets a face layer at its top, the solver its fields.
void takeDemBed(const CaseOptions& o, CaseSpec& c)
{
    const std::string& file = *o.bedFile;
    refuseBedOptions(o, file);
    const auto bed = sinterbed::coupling::readParticleBed(file);
    if (bed.potDiameter) takeBedPot(o, file, *bed.potDiameter, c);
    if (bed.shaped() && o.sphericity && *o.sphericity != 1)
        throw std::invalid_argument(fmt::format(
            "--sphericity {}: the DEM bed in {} holds shaped granules, and the flow takes each cell's "
            "sphericity from their bodies; leave --sphericity out",
            *o.sphericity, file));
    c.bed.source = "registry";
    c.bed.bedFile = std::filesystem::absolute(file).string();
    if (!o.bedHeightMm) c.pot.bedHeight = bed.bedHeight;
    else if (bed.bedHeight > c.pot.bedHeight * (1 + 1e-6))
        throw std::invalid_argument(fmt::format(
            "--bed-height-mm {}: the DEM bed in {} is {:.2f} mm tall, taller than the pot's bed section; "
            "leave --bed-height-mm out to take the DEM bed's height",
            *o.bedHeightMm, file, 1e3 * bed.bedHeight));
    // The coupling maps the bed cell by cell; the bed's own means go into the prescribed entries,
    // so that a case switched to source prescribed by hand is the same bed on average.
    c.bed.particleDiameter = sauterDiameterInPot(bed, file, c.pot.diameter);
    c.bed.porosity = bed.porosityOverall;
    if (c.bed.coupling == "two-way") {
        const auto ckpt = std::filesystem::absolute(file).parent_path() / "checkpoint.h5";
        if (!std::filesystem::exists(ckpt))
            throw std::invalid_argument(fmt::format("--coupling two-way: no packer checkpoint {} beside the bed file "
                                                    "(two-way restarts the DEM from it)", ckpt.string()));
        c.bed.checkpointFile = ckpt.string();
    }
}

}  // namespace

sinterbed::foamcase::CaseSpec CaseOptions::spec() const
{
    CaseSpec c = recipe.empty() ? CaseSpec{} : sinterbed::foamcase::loadCaseRecipe(recipe);
    overridePotAndMesh(*this, c);
    overrideBed(*this, c);
    overrideFlowAndSolver(*this, c);
    if (bedFile) takeDemBed(*this, c);
    c.buildDir = sinterbed::app::toolDir();
    sinterbed::foamcase::validate(c);
    return c;
}
