#include <nlohmann/json.hpp>

#include "sinterbedCoupling.H"
#include "addToRunTimeSelectionTable.H"
#include "zeroGradientFvPatchFields.H"
#include "uniformDimensionedFields.H"
#include "gasProperties.H"
#include "bedFields.H"
#include "particleDragVtp.hpp"

#include <fstream>

namespace Foam
{
namespace functionObjects
{
    defineTypeNameAndDebug(sinterbedCoupling, 0);
    addToRunTimeSelectionTable(functionObject, sinterbedCoupling, dictionary);
}
}

Foam::functionObjects::sinterbedCoupling::sinterbedCoupling
(
    const word& name, const Time& runTime, const dictionary& dict
)
:
    fvMeshFunctionObject(name, runTime, dict),
    mapping_(mesh_)
{
    read(dict);
}

bool Foam::functionObjects::sinterbedCoupling::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    options_ = sinterbed::readCouplingOptions(dict, time_, name());
    requireBedFields(dict);
    if (options_.twoWay && functionObject::postProcess)
    {
        return useWrittenBed(dict);
    }
    if (options_.twoWay && !twoWay_)
    {
        twoWay_.reset(new sinterbed::twoWayBed(mesh_));
    }
    loadBed(dict);
    initialBedHeight_ = bed_.bedHeight;
    initialPorosity_ = bed_.porosityOverall;
    if (options_.twoWay)
    {
        twoWay_->registerMovingFlag();
    }
    mapBed();
    return true;
}

void Foam::functionObjects::sinterbedCoupling::requireBedFields(const dictionary& dict) const
{
    // The solver registers the fields this object fills (bedProperties source
    // registry). An error here is one OpenFOAM does not demote to a warning.
    for (const word& f : {"alpha.air", "dp", "sphericity"})
    {
        if (!mesh_.foundObject<volScalarField>(f))
        {
            FatalIOErrorInFunction(dict) << type() << " " << name() << ": the field " << f
                << " is not registered: the solver must register the bed fields before the "
                << "function objects load (packedBedFoam with bedProperties source registry)"
                << exit(FatalIOError);
        }
    }
    if (!mesh_.foundObject<volVectorField>("U.particles"))
    {
        FatalIOErrorInFunction(dict) << type() << " " << name() << ": the field U.particles is not "
            << "registered (packedBedFoam with bedProperties source registry registers it)"
            << exit(FatalIOError);
    }
}

bool Foam::functionObjects::sinterbedCoupling::useWrittenBed(const dictionary& dict)
{
    // The bed moved during the run; the DEM's state at an earlier time is gone.
    // The run wrote the moved bed's fields at each write: bedFields read them.
    const word mapped(Foam::sinterbed::bedFields::bedMappedName);
    if
    (
        !mesh_.foundObject<uniformDimensionedScalarField>(mapped)
     || mesh_.lookupObject<uniformDimensionedScalarField>(mapped).value() <= 0
    )
    {
        FatalIOErrorInFunction(dict) << type() << " " << name() << " (mode twoWay): the bed "
            << "moved during the run, and time " << time_.timeName() << " holds no written bed "
            << "fields to post-process it with; mapping " << options_.bedFile << " would give the bed "
            << "as poured" << exit(FatalIOError);
    }
    Info<< type() << " " << name() << " (mode twoWay): post-processing the bed fields the run "
        << "wrote at time " << time_.timeName() << "; the DEM is not restarted, and "
        << "coupling.json, " << options_.forcesFile.name() << " and " << options_.bedOutFile.name()
        << " stay as the run wrote them" << endl;
    postProcessMoved_ = true;
    return true;
}

void Foam::functionObjects::sinterbedCoupling::loadBed(const dictionary& dict)
{
    try
    {
        bed_ = ::sinterbed::coupling::readParticleBed(options_.bedFile);
        if (options_.twoWay)
        {
            bed_ = twoWay_->restart(options_);
        }
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(dict) << (options_.twoWay ? "bedFile/checkpointFile: " : "bedFile: ")
            << e.what() << exit(FatalIOError);
    }
    if (bed_.shaped() && options_.mapping.sphericity != 1)
    {
        FatalIOErrorInFunction(dict) << "sphericity = " << options_.mapping.sphericity << ": the bed in "
            << options_.bedFile << " holds shaped granules, and each cell's sphericity comes from their "
            << "bodies; remove the entry or set it to 1 (another value is for a bed of spheres standing "
            << "for granules of another shape)" << exit(FatalIOError);
    }
}

void Foam::functionObjects::sinterbedCoupling::mapBed()
{
    mapping_.map(bed_, options_.mapping, options_.bedFile);
    // A remap of the moving bed: exchange() reports it.
    if (twoWay_ && twoWay_->exchanges() > 0) return;
    reportMapping();
}

void Foam::functionObjects::sinterbedCoupling::reportMapping() const
{
    const sinterbed::bedMapping::summary& m = mapping_.last();
    const volScalarField& alpha = mesh_.lookupObject<volScalarField>(sinterbed::bedFields::alphaName);
    Info<< type() << " " << name() << ": " << m.particles << " particles from " << options_.bedFile << nl
        << "    solid volume: particles " << m.solidParticles << " m3, deposited " << m.solidDeposited
        << " m3 (rel. " << (m.solidDeposited/m.solidParticles - 1) << "), smoothed " << m.solidSmoothed
        << " m3 (rel. " << (m.solidSmoothed/m.solidParticles - 1) << ")" << nl
        << "    " << m.samplesUsed
        << (bed_.shaped() ? " samples through each granule's body" : " samples per particle")
        << ", smoothing length " << m.smoothingLength << " m (" << options_.mapping.smoothingWidth
        << " Sauter-mean diameters of " << m.sauterDiameter << " m)" << nl
        << "    fluid fraction " << gMin(alpha) << " .. " << gMax(alpha) << "; " << m.floored
        << " cells floored at alphaMin " << options_.mapping.alphaMin << endl;
    if (bed_.shaped())
    {
        Info<< "    shaped granules: sphericity " << m.sphericityMin << " .. " << m.sphericityMax
            << ", surface-weighted harmonic mean " << m.sphericityMean << "; each cell's from the granules in it"
            << endl;
    }
    if (m.lost > 0)
    {
        WarningInFunction << m.lost << " sub-particle samples found no cell" << endl;
    }
}

bool Foam::functionObjects::sinterbedCoupling::execute()
{
    if (postProcessMoved_) return true;
    // One-way: the bed is rigid, nothing to do between writes.
    if (!options_.twoWay || !twoWay_->due(options_)) return true;
    exchange();
    return true;
}

void Foam::functionObjects::sinterbedCoupling::exchange()
{
    computeForces();
    if (force_.empty()) return;  // a bed without particles
    const ::sinterbed::coupling::AdvanceReport rep = twoWay_->advance(force_, options_);
    const scalar heightBefore = bed_.bedHeight;
    bed_ = twoWay_->snapshot();
    mapBed();
    const scalar dMean = mapping_.last().sauterDiameter;
    twoWay_->judge(rep, bed_.bedHeight - heightBefore, dMean, options_);
    const bool settled = twoWay_->settled();
    Info<< type() << " " << name() << ": exchange " << twoWay_->exchanges() << ", DEM t = "
        << twoWay_->time() << " s (" << rep.steps << " steps, " << rep.wallSeconds << " s wall): drag "
        << totalDrag_ << " N, max displacement " << rep.maxDisplacement/dMean << " d, skeleton "
        << rep.skeletonDisplacement/dMean << " d, mean dz "
        << rep.meanDisplacementZ << " m, bed height " << bed_.bedHeight << " m, porosity "
        << bed_.porosityOverall << (settled ? (twoWay_->atRest() ? " (settled)"
        : " (maxExchanges reached before the bed came to rest: bed left as it is)") : "")
        << endl;
}

void Foam::functionObjects::sinterbedCoupling::computeForces()
{
    // Without the solver's drag coefficient and gas the forces would be zeros.
    if (!foundObject<volScalarField>("Kd") || !foundObject<::Foam::sinterbed::gasProperties>("gasProperties"))
    {
        FatalErrorInFunction << type() << " " << name() << ": the drag coefficient Kd or the "
            << "gasProperties are not registered; the particle forces need the solver's "
            << "(packedBedFoam registers both)" << exit(FatalError);
    }
    const volScalarField& Kd = lookupObject<volScalarField>("Kd");
    const volVectorField& U = lookupObject<volVectorField>("U");
    const volVectorField& Up = lookupObject<volVectorField>("U.particles");
    const volScalarField& alpha = lookupObject<volScalarField>("alpha.air");
    const scalar rho = lookupObject<::Foam::sinterbed::gasProperties>("gasProperties").rho();

    // The exchange force f = rho Kd (U - Up) per unit solid volume.
    volVectorField g(IOobject("dragPerSolid", time_.timeName(), mesh_), mesh_,
        dimensionedVector("0", dimForce/dimVolume, Zero), zeroGradientFvPatchVectorField::typeName);
    forAll(g, c)
    {
        const scalar s = 1 - alpha[c];
        g[c] = s > 1e-9 ? rho*Kd[c]*(U[c] - Up[c])/s : vector::zero;
    }
    g.correctBoundaryConditions();
    totalDrag_ = returnReduce(mapping_.particleForces(bed_, g, force_), sumOp<vector>());
    const vector fluidSide = gSum((rho*Kd.primitiveField()*(U.primitiveField() - Up.primitiveField()))
                                  *mesh_.V().field());
    Log << type() << " " << name() << ": drag on the particles " << totalDrag_ << " N, on the gas "
        << -fluidSide << " N" << endl;
}

bool Foam::functionObjects::sinterbedCoupling::write()
{
    if (postProcessMoved_) return true;
    computeForces();
    writeParticleFiles();
    if (Pstream::master())
    {
        writeCouplingJson();
        if (twoWay_) twoWay_->writeBed(options_.bedOutFile);
    }
    return true;
}

void Foam::functionObjects::sinterbedCoupling::writeParticleFiles()
{
    // Gather the forces (each particle's centre is on exactly one processor).
    List<vector> all(force_.size(), Zero);
    forAll(all, i) all[i] = vector(force_[i][0], force_[i][1], force_[i][2]);
    Pstream::listCombineGather(all, plusEqOp<vector>());
    if (!Pstream::master()) return;
    std::vector<std::array<double, 3>> out(all.size());
    forAll(all, i) out[i] = {all[i].x(), all[i].y(), all[i].z()};
    try
    {
        ::sinterbed::coupling::writeParticleForces(options_.forcesFile, options_.bedFile, out, time_.value());
        mkDir(options_.dragVtpFile.path());
        ::sinterbed::coupling::writeParticleDragVtp(options_.dragVtpFile, bed_, out);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << "writing " << options_.forcesFile << " and " << options_.dragVtpFile
            << ": " << e.what() << exit(FatalError);
    }
}

void Foam::functionObjects::sinterbedCoupling::writeCouplingJson() const
{
    const fileName dir = time_.globalPath()/"postProcessing"/name();
    mkDir(dir);
    const sinterbed::bedMapping::summary& m = mapping_.last();
    const bool atRest = twoWay_ && twoWay_->atRest();
    const bool settled = twoWay_ && twoWay_->settled();
    // A JSON document (keys in this order), every double in its shortest exact form.
    nlohmann::ordered_json j;
    j["particles"] = bed_.radius.size();
    j["solid_volume_particles_m3"] = m.solidParticles;
    j["solid_volume_deposited_m3"] = m.solidDeposited;
    j["solid_volume_smoothed_m3"] = m.solidSmoothed;
    j["samples_per_particle"] = options_.mapping.samplesPerParticle;
    j["smoothing_width_diameters"] = options_.mapping.smoothingWidth;
    j["drag_on_particles_N"] = {totalDrag_.x(), totalDrag_.y(), totalDrag_.z()};
    j["mode"] = options_.twoWay ? "twoWay" : "oneWay";
    j["dem_bed_height_initial_m"] = initialBedHeight_;
    j["dem_porosity_initial"] = initialPorosity_;
    j["dem_bed_height_m"] = bed_.bedHeight;
    j["dem_porosity_overall"] = bed_.porosityOverall;
    j["exchanges"] = twoWay_ ? twoWay_->exchanges() : label(0);
    // A two-way bed is settled only when it came to rest, not when maxExchanges stopped it.
    j["bed_settled"] = options_.twoWay ? atRest : true;
    j["max_exchanges_reached"] = options_.twoWay && settled && !atRest;
    j["last_max_displacement_m"] = twoWay_ ? twoWay_->lastMaxDisplacement() : scalar(0);
    j["dem_time_s"] = twoWay_ ? twoWay_->time() : scalar(0);
    j["dem_wall_seconds"] = twoWay_ ? twoWay_->demSeconds() : scalar(0);
    std::ofstream os(dir/"coupling.json");
    os << j.dump(2) << '\n';
    if (!os)
    {
        FatalErrorInFunction << "cannot write " << dir/"coupling.json" << exit(FatalError);
    }
}
