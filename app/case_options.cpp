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

sinterbed::foamcase::CaseSpec CaseOptions::spec() const
{
    using namespace sinterbed::foamcase;
    CaseSpec c = recipe.empty() ? CaseSpec{} : loadCaseRecipe(recipe);
    const double mm = 1e-3;
    if (drive) c.flow.drive = *drive == "suction" ? Drive::Suction : Drive::Velocity;
    if (velocity) c.flow.superficialVelocity = *velocity;
    if (suctionMmH2O) c.flow.suction = 9.80665 * *suctionMmH2O;
    if (diameterMm) c.pot.diameter = mm * *diameterMm;
    if (bedHeightMm) c.pot.bedHeight = mm * *bedHeightMm;
    if (freeboardMm) c.pot.freeboard = mm * *freeboardMm;
    if (plenumMm) c.pot.plenum = mm * *plenumMm;
    if (cellSizeMm) c.mesh.cellSize = mm * *cellSizeMm;
    if (axialCellSizeMm) c.mesh.axialCellSize = mm * *axialCellSizeMm;
    if (wallGrading) c.mesh.wallGrading = *wallGrading;
    if (source) c.bed.source = *source;
    if (porosity) c.bed.porosity = *porosity;
    if (particleDiameterMm) c.bed.particleDiameter = mm * *particleDiameterMm;
    if (sphericity) c.bed.sphericity = *sphericity;
    if (radialProfile) c.bed.radialProfile = *radialProfile;
    if (wallPorosity) c.bed.wallPorosity = *wallPorosity;
    if (decayLengthMm) c.bed.decayLength = mm * *decayLengthMm;
    if (endCells) c.bed.endCells = *endCells;
    if (switching) c.bed.switching = *switching;
    if (drag) c.flow.drag = *drag;
    if (ergunPreset) c.flow.ergunPreset = *ergunPreset;
    if (ergunA) c.flow.ergunA = *ergunA;
    if (ergunB) c.flow.ergunB = *ergunB;
    if (density) c.flow.density = *density;
    if (smoothingWidth) c.bed.smoothingWidth = *smoothingWidth;
    if (samplesPerParticle) c.bed.samplesPerParticle = *samplesPerParticle;
    if (coupling) c.bed.coupling = *coupling;
    if (demTimePerExchange) c.bed.demTimePerExchange = *demTimePerExchange;
    if (couplingInterval) c.bed.couplingInterval = *couplingInterval;
    if (maxExchanges) c.bed.maxExchanges = *maxExchanges;
    if (bedFile) {
        // A DEM bed: the mesh gets a face layer at its top, the solver its fields.
        const auto bed = sinterbed::coupling::readParticleBed(*bedFile);
        if (bed.shaped() && sphericity && *sphericity != 1)
            throw std::invalid_argument(fmt::format(
                "--sphericity {}: the DEM bed in {} holds shaped granules, and the flow takes each cell's "
                "sphericity from their bodies; leave --sphericity out",
                *sphericity, *bedFile));
        c.bed.source = "registry";
        c.bed.bedFile = std::filesystem::absolute(*bedFile).string();
        if (!bedHeightMm) c.pot.bedHeight = bed.bedHeight;
        else if (bed.bedHeight > c.pot.bedHeight * (1 + 1e-6))
            throw std::invalid_argument(fmt::format(
                "--bed-height-mm {}: the DEM bed in {} is {:.2f} mm tall, taller than the pot's bed section; "
                "leave --bed-height-mm out to take the DEM bed's height",
                *bedHeightMm, *bedFile, 1e3 * bed.bedHeight));
        double dsum = 0;
        for (std::size_t i = 0; i < bed.radius.size(); ++i) {
            const auto& x = bed.position[i];
            dsum += 2 * bed.radius[i];
            // The bed's reader checks the pot the bed was packed in; this case's pot (--diameter-mm
            // or the case recipe) may be narrower, and a particle as wide as it blocks the pot.
            if (!(2 * bed.radius[i] < c.pot.diameter))
                throw std::invalid_argument(fmt::format(
                    "--bed-file {}: particle {} has diameter {:.6g} mm, not smaller than the case's pot "
                    "diameter {:.6g} mm (the bed was packed in another pot?)",
                    *bedFile, i, 2e3 * bed.radius[i], 1e3 * c.pot.diameter));
            // Soft contacts press particles into the wall (a soft fine granule under coarse
            // ones by half its radius and more): only a centre outside the pot is refused;
            // the mapping moves samples beyond the wall back inside (no solid volume lost).
            if (std::hypot(x[0], x[1]) > 0.5 * c.pot.diameter)
                throw std::invalid_argument(fmt::format(
                    "--bed-file: particle {} (radius {} m) at r = {} m does not fit the pot of diameter {} m",
                    i, bed.radius[i], std::hypot(x[0], x[1]), c.pot.diameter));
        }
        c.bed.particleDiameter = dsum / double(bed.radius.size());
        if (c.bed.coupling == "two-way") {
            const auto ckpt = std::filesystem::absolute(*bedFile).parent_path() / "checkpoint.h5";
            if (!std::filesystem::exists(ckpt))
                throw std::invalid_argument(fmt::format("--coupling two-way: no packer checkpoint {} beside the bed file "
                                                        "(two-way restarts the DEM from it)", ckpt.string()));
            c.bed.checkpointFile = ckpt.string();
        }
    }
    if (temperature) c.flow.temperature = *temperature;
    if (np) c.solver.np = *np;
    if (maxIterations) c.solver.maxIterations = *maxIterations;
    if (tolerance) c.solver.pressureDropTolerance = *tolerance;
    if (transient) c.solver.steady = false;
    c.buildDir = sinterbed::app::toolDir();
    validate(c);
    return c;
}
