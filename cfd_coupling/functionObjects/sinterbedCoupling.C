#include <nlohmann/json.hpp>

#include "sinterbedCoupling.H"
#include "addToRunTimeSelectionTable.H"
#include "fvm.H"
#include "fvc.H"
#include "meshSearch.H"
#include "wallPolyPatch.H"
#include "zeroGradientFvPatchFields.H"
#include "OFstream.H"
#include "gasProperties.H"
#include "uniformDimensionedFields.H"
#include "bedFields.H"
#include "particleDragVtp.hpp"
#include "sinterbed/cfd/particle_samples.hpp"

#include <cmath>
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
    samplesPerParticle_(64),
    smoothingWidth_(1),
    sphericity_(1),
    alphaMin_(0.1)
{
    read(dict);
}

bool Foam::functionObjects::sinterbedCoupling::read(const dictionary& dict)
{
    fvMeshFunctionObject::read(dict);
    // Relative file names are relative to the case folder (the global one in a
    // parallel run, not processorN/), so that a case can be moved with its bed;
    // "<constant>/bed.h5" works as well.
    auto caseFile = [&](fileName f)
    {
        f.expand();
        return f.isAbsolute() ? f : fileName(time_.globalPath()/f);
    };
    bedFile_ = caseFile(dict.get<fileName>("bedFile"));
    forcesFile_ = caseFile(dict.getOrDefault<fileName>("forcesFile", "particleForces.h5"));
    dragVtpFile_ = caseFile(dict.getOrDefault<fileName>
    (
        "dragVtpFile", fileName("postProcessing")/name()/"particleDrag.vtp"
    ));
    samplesPerParticle_ = dict.getOrDefault<label>("samplesPerParticle", 64);
    smoothingWidth_ = dict.getOrDefault<scalar>("smoothingWidth", 1);
    sphericity_ = dict.getOrDefault<scalar>("sphericity", 1);
    alphaMin_ = dict.getOrDefault<scalar>("alphaMin", 0.1);
    const word mode = dict.getOrDefault<word>("mode", "oneWay");
    if (mode != "oneWay" && mode != "twoWay")
    {
        FatalIOErrorInFunction(dict) << "mode = " << mode
            << " is not allowed: it must be oneWay or twoWay" << exit(FatalIOError);
    }
    twoWay_ = mode == "twoWay";
    checkpointFile_ = caseFile(dict.getOrDefault<fileName>("checkpointFile", bedFile_.path()/"checkpoint.h5"));
    bedOutFile_ = caseFile(dict.getOrDefault<fileName>("bedOutFile", "bedCoupled.h5"));
    couplingInterval_ = dict.getOrDefault<label>("couplingInterval", 10);
    couplingStart_ = dict.getOrDefault<label>("couplingStart", 50);
    demTimePerExchange_ = dict.getOrDefault<scalar>("demTimePerExchange", 0.01);
    settledDisplacement_ = dict.getOrDefault<scalar>("settledDisplacement", 0.001);
    maxExchanges_ = dict.getOrDefault<label>("maxExchanges", 200);
    demThreads_ = dict.getOrDefault<label>("demThreads", 0);
    if (couplingInterval_ < 1)
    {
        FatalIOErrorInFunction(dict) << "couplingInterval = " << couplingInterval_
            << " is not allowed: it must be >= 1 (solver iterations)" << exit(FatalIOError);
    }
    if (!(demTimePerExchange_ > 0))
    {
        FatalIOErrorInFunction(dict) << "demTimePerExchange = " << demTimePerExchange_
            << " is not allowed: it must be > 0 (s)" << exit(FatalIOError);
    }
    if (!(settledDisplacement_ >= 0) || maxExchanges_ < 0 || demThreads_ < 0 || couplingStart_ < 0)
    {
        FatalIOErrorInFunction(dict) << "settledDisplacement (" << settledDisplacement_
            << "), maxExchanges (" << maxExchanges_ << "), couplingStart (" << couplingStart_
            << ") and demThreads (" << demThreads_
            << ") must be >= 0" << exit(FatalIOError);
    }
    if (samplesPerParticle_ < 8 || samplesPerParticle_ > 4096)
    {
        FatalIOErrorInFunction(dict) << "samplesPerParticle = " << samplesPerParticle_
            << " is not allowed: it must lie in [8, 4096]" << exit(FatalIOError);
    }
    if (!(smoothingWidth_ >= 0))
    {
        FatalIOErrorInFunction(dict) << "smoothingWidth = " << smoothingWidth_
            << " is not allowed: it must be >= 0 (particle diameters)" << exit(FatalIOError);
    }
    if (!(sphericity_ > 0 && sphericity_ <= 1))
    {
        FatalIOErrorInFunction(dict) << "sphericity = " << sphericity_
            << " is not allowed: it must lie in (0, 1]" << exit(FatalIOError);
    }
    if (!(alphaMin_ > 0 && alphaMin_ < 1))
    {
        FatalIOErrorInFunction(dict) << "alphaMin = " << alphaMin_
            << " is not allowed: it must lie in (0, 1)" << exit(FatalIOError);
    }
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
    if (twoWay_ && functionObject::postProcess)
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
                << "fields to post-process it with; mapping " << bedFile_ << " would give the bed "
                << "as poured" << exit(FatalIOError);
        }
        Info<< type() << " " << name() << " (mode twoWay): post-processing the bed fields the run "
            << "wrote at time " << time_.timeName() << "; the DEM is not restarted, and "
            << "coupling.json, " << forcesFile_.name() << " and " << bedOutFile_.name()
            << " stay as the run wrote them" << endl;
        postProcessMoved_ = true;
        return true;
    }
    try
    {
        bed_ = ::sinterbed::coupling::readParticleBed(bedFile_);
        if (twoWay_)
        {
            live_.reset(new ::sinterbed::coupling::LiveBed(bedFile_, checkpointFile_, demThreads_));
            bed_ = live_->snapshot();  // same rows as the file, plus the DEM's own bed report
        }
    }
    catch (const std::exception& e)
    {
        FatalIOErrorInFunction(dict) << (twoWay_ ? "bedFile/checkpointFile: " : "bedFile: ") << e.what()
            << exit(FatalIOError);
    }
    if (bed_.shaped() && sphericity_ != 1)
    {
        FatalIOErrorInFunction(dict) << "sphericity = " << sphericity_ << ": the bed in " << bedFile_
            << " holds shaped granules, and each cell's sphericity comes from their bodies; remove the "
            << "entry or set it to 1 (another value is for a bed of spheres standing for granules of "
            << "another shape)" << exit(FatalIOError);
    }
    initialBedHeight_ = bed_.bedHeight;
    initialPorosity_ = bed_.porosityOverall;
    if (twoWay_ && !mesh_.foundObject<uniformDimensionedScalarField>("bedMoving"))
    {
        auto* flag = new uniformDimensionedScalarField
        (
            IOobject("bedMoving", time_.timeName(), mesh_, IOobject::NO_READ, IOobject::NO_WRITE),
            dimensionedScalar("bedMoving", dimless, 1)
        );
        flag->store();
    }
    mapBed();
    return true;
}

Foam::tmp<Foam::volScalarField> Foam::functionObjects::sinterbedCoupling::smooth
(
    const volScalarField& raw, scalar L
) const
{
    tmp<volScalarField> tf(new volScalarField("smoothed(" + raw.name() + ")", raw));
    if (L <= 0) return tf;
    volScalarField& f = tf.ref();
    fvScalarMatrix eqn
    (
        fvm::Sp(dimensionedScalar("one", dimless, 1), f)
      - fvm::laplacian(dimensionedScalar("L2", dimArea, L*L), f)
     ==
        raw
    );
    dictionary solverDict;
    solverDict.add("solver", "PCG");
    solverDict.add("preconditioner", "DIC");
    solverDict.add("tolerance", 1e-14);
    solverDict.add("relTol", 0.0);
    eqn.solve(solverDict);
    return tf;
}

void Foam::functionObjects::sinterbedCoupling::mapBed()
{
    const label n = label(bed_.radius.size());

    // The polygonal wall's inscribed radius (samples are pulled inside it) and
    // its corners' radius (the case generator puts them just outside the pot's
    // circle, so that the polygon has the pot's area). The facets' centres lie
    // inside the circle: a fine resting on the pot wall can have its centre
    // outside the polygon, and it is still in the pot.
    scalar rIn = GREAT, rPot = 0;
    for (const polyPatch& pp : mesh_.boundaryMesh())
    {
        if (!isA<wallPolyPatch>(pp)) continue;
        forAll(pp, i)
        {
            const vector nf = pp.faceAreas()[i]/mag(pp.faceAreas()[i]);
            if (mag(nf.z()) > 0.5) continue;
            const point& c = pp.faceCentres()[i];
            rIn = min(rIn, Foam::sqrt(sqr(c.x()) + sqr(c.y())));
            for (const label pi : pp[i])
            {
                const point& q = mesh_.points()[pi];
                rPot = max(rPot, Foam::sqrt(sqr(q.x()) + sqr(q.y())));
            }
        }
    }
    reduce(rIn, minOp<scalar>());
    reduce(rPot, maxOp<scalar>());
    rIn *= 1 - 1e-9;
    const boundBox bb(mesh_.points(), true);
    const scalar zLo = bb.min().z() + 1e-9*bb.mag(), zHi = bb.max().z() - 1e-9*bb.mag();
    auto inside = [&](point p)
    {
        const scalar r = Foam::sqrt(sqr(p.x()) + sqr(p.y()));
        if (r > rIn) { p.x() *= rIn/r; p.y() *= rIn/r; }
        p.z() = min(max(p.z(), zLo), zHi);
        return p;
    };

    // Impossible geometry: a particle centre outside the pot. dMean is the Sauter
    // mean (sum d^3 / sum d^2): the diameter that carries the bed's surface, and the
    // length the smoothing width is given in; for a wide size distribution the
    // arithmetic mean is set by the fines (1.5 mm against 3.9 mm for the base case).
    scalar dMean = 0, volume = 0, area2 = 0;
    for (label i = 0; i < n; ++i)
    {
        const auto& x = bed_.position[i];
        const scalar r = bed_.radius[i];
        if (Foam::sqrt(sqr(x[0]) + sqr(x[1])) > rPot*(1 + 1e-9) + r || x[2] < zLo - r || x[2] > zHi + r)
        {
            FatalErrorInFunction
                << "Particle " << i << " of " << bedFile_ << " at (" << x[0] << " " << x[1] << " "
                << x[2] << ") lies outside the mesh (wall corners at radius " << rPot << " m, z from " << zLo
                << " to " << zHi << " m): the bed does not fit this pot" << exit(FatalError);
        }
        volume += 4.0/3.0*M_PI*r*r*r;
        area2 += 4*M_PI*r*r;
    }
    dMean = 6*volume/area2;
    sauterDiameter_ = dMean;
    solidParticles_ = volume;

    volScalarField::Internal vs(IOobject("vsRaw", time_.timeName(), mesh_), mesh_, dimensionedScalar("0", dimless, 0));
    volScalarField::Internal as(IOobject("asRaw", time_.timeName(), mesh_), mesh_, dimensionedScalar("0", dimless/dimLength, 0));
    volVectorField::Internal mom(IOobject("momRaw", time_.timeName(), mesh_), mesh_, dimensionedVector("0", dimVelocity, Zero));
    // sphericity times solid fraction: smoothed like the solid, their ratio is each cell's
    // volume-weighted sphericity
    volScalarField::Internal ps(IOobject("psRaw", time_.timeName(), mesh_), mesh_, dimensionedScalar("0", dimless, 0));

    const ::sinterbed::coupling::ParticleSamples samples(bed_, samplesPerParticle_);
    const scalar m = samples.perParticle();
    meshSearch search(mesh_);
    const labelList previousCentre(centreCell_.size() == n ? centreCell_ : labelList());
    centreCell_.setSize(n);
    samplesUsed_ = label(samples.perParticle());
    sampleCell_.setSize(n*samplesUsed_, -1);
    label lost = 0;
    auto samplePoint = [&](label i, label k)
    {
        const auto q = samples.point(bed_, i, k);
        return inside(point(q[0], q[1], q[2]));
    };
    for (label i = 0; i < n; ++i)
    {
        const auto& x = bed_.position[i];
        const point c(x[0], x[1], x[2]);
        // A moved bed: walk from the particle's previous cell (it moved little).
        centreCell_[i] = previousCentre.size() && previousCentre[i] >= 0
            ? search.findCell(inside(c), previousCentre[i], false) : -1;
        if (centreCell_[i] < 0) centreCell_[i] = search.findCell(inside(c), -1, true);
        label seed = centreCell_[i];
        for (label k = 0; k < samplesUsed_; ++k)
        {
            const label celli = search.findCell(samplePoint(i, k), seed, true);
            if (celli < 0) continue;  // on another processor, or missed (below)
            sampleCell_[i*samplesUsed_ + k] = celli;
            seed = celli;
        }
    }

    // Samples inside the polygon that no processor's cell test took (warped
    // cells next to the curved wall): the processor with the nearest cell
    // centre keeps each, so every sample is deposited exactly once.
    {
        // max(): a size GCC can see is non-negative (else it warns on new bool[n])
        List<bool> found(max(label(0), sampleCell_.size()));
        forAll(found, j) found[j] = sampleCell_[j] >= 0;
        Pstream::listCombineGather(found, orEqOp<bool>());
        Pstream::listCombineScatter(found);
        DynamicList<label> missed;
        forAll(found, j) if (!found[j]) missed.append(j);
        List<scalar> dist(missed.size(), GREAT);
        labelList nearest(missed.size(), -1);
        forAll(missed, q)
        {
            const point p = samplePoint(missed[q]/samplesUsed_, missed[q] % samplesUsed_);
            nearest[q] = search.findNearestCell(p, -1, true);
            if (nearest[q] >= 0) dist[q] = magSqr(mesh_.C()[nearest[q]] - p);
        }
        List<scalar> best(dist);
        Pstream::listCombineGather(best, minEqOp<scalar>());
        Pstream::listCombineScatter(best);
        // Ties: the lowest processor number wins.
        labelList owner(missed.size(), Pstream::nProcs());
        forAll(missed, q) if (nearest[q] >= 0 && dist[q] == best[q]) owner[q] = Pstream::myProcNo();
        Pstream::listCombineGather(owner, minEqOp<label>());
        Pstream::listCombineScatter(owner);
        forAll(missed, q)
        {
            if (owner[q] == Pstream::myProcNo()) sampleCell_[missed[q]] = nearest[q];
            else if (owner[q] == Pstream::nProcs()) ++lost;
        }
    }
    // A shaped bed: the granules' sphericities (their range and volume-weighted mean: cells
    // without solid take the mean, which no drag sees there).
    std::pair<scalar, scalar> psiRange(1, 0);
    scalar psiVolume = 0;
    for (label i = 0; i < n; ++i)
    {
        const scalar r = bed_.radius[i];
        const vector v(bed_.velocity[i][0], bed_.velocity[i][1], bed_.velocity[i][2]);
        // A shaped granule's area is its equal-volume sphere's: dp is then the equal-volume
        // diameter, and the shape enters the drag once, through the sphericity.
        const scalar Vp = 4.0/3.0*M_PI*r*r*r, Ap = 4*M_PI*r*r, psi = samples.sphericity(bed_, i);
        psiRange = {min(psiRange.first, psi), max(psiRange.second, psi)};
        psiVolume += psi*Vp;
        for (label k = 0; k < samplesUsed_; ++k)
        {
            const label celli = sampleCell_[i*samplesUsed_ + k];
            if (celli < 0) continue;
            vs[celli] += Vp/m;
            as[celli] += Ap/m;
            mom[celli] += Vp/m*v;
            ps[celli] += psi*Vp/m;
        }
    }
    vs.field() /= mesh_.V().field();
    as.field() /= mesh_.V().field();
    ps.field() /= mesh_.V().field();
    mom.field() /= mesh_.V().field();

    auto field = [&](const word& nm, const volScalarField::Internal& in)
    {
        tmp<volScalarField> t(new volScalarField(IOobject(nm, time_.timeName(), mesh_), mesh_,
            dimensionedScalar("0", in.dimensions(), 0), zeroGradientFvPatchScalarField::typeName));
        t.ref().primitiveFieldRef() = in.field();
        t.ref().correctBoundaryConditions();
        return t;
    };
    const scalar psiMean = psiVolume/volume;
    const scalar L = smoothingWidth_*dMean;
    smoothingLength_ = L;
    const volScalarField solidRaw(field("solidFractionRaw", vs));
    const volScalarField solid(smooth(solidRaw, L));
    const volScalarField area(smooth(field("specificAreaRaw", as), L));
    const volScalarField psiSolid(smooth(field("sphericitySolidRaw", ps), L));
    volVectorField momS(IOobject("momSmooth", time_.timeName(), mesh_), mesh_,
        dimensionedVector("0", dimVelocity, Zero), zeroGradientFvPatchVectorField::typeName);
    for (direction d = 0; d < 3; ++d)
    {
        volScalarField::Internal comp(IOobject("c", time_.timeName(), mesh_), mesh_, dimensionedScalar("0", dimVelocity, 0));
        comp.field() = mom.field().component(d);
        tmp<volScalarField> cs = smooth(field("momRaw" + Foam::name(d), comp), L);
        momS.primitiveFieldRef().replace(d, cs().primitiveField());
    }

    solidRaw_ = gSum(solidRaw.primitiveField()*mesh_.V().field());
    solidSmoothed_ = gSum(solid.primitiveField()*mesh_.V().field());

    volScalarField& alpha = mesh_.lookupObjectRef<volScalarField>("alpha.air");
    volScalarField& dp = mesh_.lookupObjectRef<volScalarField>("dp");
    volScalarField& phi = mesh_.lookupObjectRef<volScalarField>("sphericity");
    volVectorField& Up = mesh_.lookupObjectRef<volVectorField>("U.particles");
    label floored = 0;
    forAll(alpha, celli)
    {
        const scalar s = max(solid[celli], 0.0);
        alpha[celli] = 1 - s;
        if (alpha[celli] < alphaMin_) { alpha[celli] = alphaMin_; ++floored; }
        dp[celli] = area[celli] > 1e-9/dMean ? 6*s/area[celli] : dMean;
        if (!(dp[celli] > 0)) dp[celli] = dMean;
        phi[celli] = bed_.shaped()
            ? (s > 1e-6 ? min(max(psiSolid[celli]/s, psiRange.first), psiRange.second) : psiMean)
            : sphericity_;
        Up[celli] = s > 1e-6 ? momS[celli]/s : vector::zero;
    }
    for (volScalarField* f : {&alpha, &dp, &phi}) f->correctBoundaryConditions();
    Up.correctBoundaryConditions();
    reduce(floored, sumOp<label>());
    // Tell the solver's bedFields (source registry) that the fields hold a bed.
    if (mesh_.foundObject<uniformDimensionedScalarField>(Foam::sinterbed::bedFields::bedMappedName))
    {
        mesh_.lookupObjectRef<uniformDimensionedScalarField>(Foam::sinterbed::bedFields::bedMappedName).value() = 1;
    }

    if (exchanges_ > 0) return;  // a remap of the moving bed: exchange() reports it
    Info<< type() << " " << name() << ": " << n << " particles from " << bedFile_ << nl
        << "    solid volume: particles " << solidParticles_ << " m3, deposited " << solidRaw_
        << " m3 (rel. " << (solidRaw_/solidParticles_ - 1) << "), smoothed " << solidSmoothed_
        << " m3 (rel. " << (solidSmoothed_/solidParticles_ - 1) << ")" << nl
        << "    " << samplesUsed_ << (bed_.shaped() ? " samples through each granule's body" : " samples per particle")
        << ", smoothing length " << L
        << " m (" << smoothingWidth_ << " Sauter-mean diameters of " << dMean << " m)" << nl
        << "    fluid fraction " << gMin(alpha) << " .. " << gMax(alpha) << "; " << floored
        << " cells floored at alphaMin " << alphaMin_ << endl;
    if (bed_.shaped())
    {
        Info<< "    shaped granules: sphericity " << psiRange.first << " .. " << psiRange.second
            << ", volume-weighted mean " << psiMean << "; each cell's from the granules in it" << endl;
    }
    if (lost > 0)
    {
        WarningInFunction << lost << " sub-particle samples found no cell" << endl;
    }
}

bool Foam::functionObjects::sinterbedCoupling::execute()
{
    if (postProcessMoved_) return true;
    // One-way: the bed is rigid, nothing to do between writes.
    if (!twoWay_ || settled_) return true;
    if (++iterations_ < couplingStart_) return true;
    if (++iterationsSinceExchange_ < couplingInterval_) return true;
    iterationsSinceExchange_ = 0;
    exchange();
    return true;
}

void Foam::functionObjects::sinterbedCoupling::exchange()
{
    computeForces();
    if (force_.empty()) return;  // the solver has not registered Kd yet
    // Every processor advances the same DEM with the drag summed over processors.
    List<vector> all(force_.size(), Zero);
    forAll(all, i) all[i] = vector(force_[i][0], force_[i][1], force_[i][2]);
    Pstream::listCombineGather(all, plusEqOp<vector>());
    Pstream::listCombineScatter(all);
    std::vector<std::array<double, 3>> F(all.size());
    forAll(all, i) F[i] = {all[i].x(), all[i].y(), all[i].z()};

    ::sinterbed::coupling::AdvanceReport rep;
    try
    {
        live_->setExternalForces(F);
        rep = live_->advance(demTimePerExchange_);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << "two-way DEM step: " << e.what() << exit(FatalError);
    }
    ++exchanges_;
    demSeconds_ += rep.wallSeconds;
    lastMaxDisplacement_ = rep.maxDisplacement;
    const scalar heightBefore = bed_.bedHeight;
    bed_ = live_->snapshot();
    mapBed();

    // At rest: no particle moved more than the threshold, or the bed as a whole (its height and
    // its skeleton, the volume-weighted displacement) did not: a soft bed's loose fines, shaken or
    // carried by the flow, go on moving through its pores long after the skeleton has stopped.
    const scalar dMean = sauterDiameter_;
    const scalar threshold = settledDisplacement_*dMean;
    atRest_ = settledDisplacement_ > 0
           && (rep.maxDisplacement < threshold
            || (mag(bed_.bedHeight - heightBefore) < threshold && rep.skeletonDisplacement < threshold));
    settled_ = atRest_ || exchanges_ >= maxExchanges_;
    if (settled_)
    {
        mesh_.lookupObjectRef<uniformDimensionedScalarField>("bedMoving").value() = 0;
    }
    Info<< type() << " " << name() << ": exchange " << exchanges_ << ", DEM t = " << live_->time()
        << " s (" << rep.steps << " steps, " << rep.wallSeconds << " s wall): drag " << totalDrag_
        << " N, max displacement " << rep.maxDisplacement/dMean << " d, skeleton "
        << rep.skeletonDisplacement/dMean << " d, mean dz "
        << rep.meanDisplacementZ << " m, bed height " << bed_.bedHeight << " m, porosity "
        << bed_.porosityOverall << (settled_ ? (atRest_ ? " (settled)"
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

    const label n = label(bed_.radius.size());
    force_.assign(n, {0, 0, 0});

    // Force per unit solid volume, smoothed by the kernel that smoothed the
    // solid fraction (its transpose in the volume-weighted inner product).
    volVectorField g(IOobject("dragPerSolid", time_.timeName(), mesh_), mesh_,
        dimensionedVector("0", dimForce/dimVolume, Zero), zeroGradientFvPatchVectorField::typeName);
    forAll(g, c)
    {
        const scalar s = 1 - alpha[c];
        g[c] = s > 1e-9 ? rho*Kd[c]*(U[c] - Up[c])/s : vector::zero;
    }
    g.correctBoundaryConditions();
    for (direction d = 0; d < 3; ++d)
    {
        volScalarField comp(IOobject("dragPerSolid" + Foam::name(d), time_.timeName(), mesh_), mesh_,
            dimensionedScalar("0", dimForce/dimVolume, 0), zeroGradientFvPatchScalarField::typeName);
        comp.primitiveFieldRef() = g.primitiveField().component(d);
        comp.correctBoundaryConditions();
        tmp<volScalarField> cs = smooth(comp, smoothingLength_);
        g.primitiveFieldRef().replace(d, cs().primitiveField());
    }
    vector total = Zero;
    for (label i = 0; i < n; ++i)
    {
        const scalar r = bed_.radius[i];
        const scalar vSample = 4.0/3.0*M_PI*r*r*r/samplesUsed_;
        vector F = Zero;
        for (label k = 0; k < samplesUsed_; ++k)
        {
            const label c = sampleCell_[i*samplesUsed_ + k];
            if (c >= 0) F += vSample*g[c];
        }
        force_[i] = {F.x(), F.y(), F.z()};
        total += F;
    }
    totalDrag_ = returnReduce(total, sumOp<vector>());
    const vector fluidSide = gSum((rho*Kd.primitiveField()*(U.primitiveField() - Up.primitiveField()))
                                  *mesh_.V().field());
    Log << type() << " " << name() << ": drag on the particles " << totalDrag_ << " N, on the gas "
        << -fluidSide << " N" << endl;
}

bool Foam::functionObjects::sinterbedCoupling::write()
{
    if (postProcessMoved_) return true;
    computeForces();

    // Gather the forces (each particle's centre is on exactly one processor).
    List<vector> all(force_.size(), Zero);
    forAll(all, i) all[i] = vector(force_[i][0], force_[i][1], force_[i][2]);
    Pstream::listCombineGather(all, plusEqOp<vector>());
    if (Pstream::master())
    {
        std::vector<std::array<double, 3>> out(all.size());
        forAll(all, i) out[i] = {all[i].x(), all[i].y(), all[i].z()};
        try
        {
            ::sinterbed::coupling::writeParticleForces(forcesFile_, bedFile_, out, time_.value());
            mkDir(dragVtpFile_.path());
            ::sinterbed::coupling::writeParticleDragVtp(dragVtpFile_, bed_, out);
        }
        catch (const std::exception& e)
        {
            FatalErrorInFunction << "writing " << forcesFile_ << " and " << dragVtpFile_ << ": " << e.what()
                << exit(FatalError);
        }
        const fileName dir = time_.globalPath()/"postProcessing"/name();
        mkDir(dir);
        // A JSON document (keys in this order), every double in its shortest exact form.
        nlohmann::ordered_json j;
        j["particles"] = bed_.radius.size();
        j["solid_volume_particles_m3"] = solidParticles_;
        j["solid_volume_deposited_m3"] = solidRaw_;
        j["solid_volume_smoothed_m3"] = solidSmoothed_;
        j["samples_per_particle"] = samplesPerParticle_;
        j["smoothing_width_diameters"] = smoothingWidth_;
        j["drag_on_particles_N"] = {totalDrag_.x(), totalDrag_.y(), totalDrag_.z()};
        j["mode"] = twoWay_ ? "twoWay" : "oneWay";
        j["dem_bed_height_initial_m"] = initialBedHeight_;
        j["dem_porosity_initial"] = initialPorosity_;
        j["dem_bed_height_m"] = bed_.bedHeight;
        j["dem_porosity_overall"] = bed_.porosityOverall;
        j["exchanges"] = exchanges_;
        // A two-way bed is settled only when it came to rest, not when maxExchanges stopped it.
        j["bed_settled"] = twoWay_ ? bool(atRest_) : true;
        j["max_exchanges_reached"] = twoWay_ && settled_ && !atRest_;
        j["last_max_displacement_m"] = lastMaxDisplacement_;
        j["dem_time_s"] = live_ ? live_->time() : 0.0;
        j["dem_wall_seconds"] = demSeconds_;
        std::ofstream os(dir/"coupling.json");
        os << j.dump(2) << '\n';
        if (!os)
        {
            FatalErrorInFunction << "cannot write " << dir/"coupling.json" << exit(FatalError);
        }
        if (live_)
        {
            try
            {
                live_->writeBed(bedOutFile_);
            }
            catch (const std::exception& e)
            {
                FatalErrorInFunction << "writing " << bedOutFile_ << ": " << e.what() << exit(FatalError);
            }
        }
    }
    return true;
}
