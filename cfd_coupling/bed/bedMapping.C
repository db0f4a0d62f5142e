#include "bedMapping.H"
#include "bedFields.H"
#include "bedSmoothing.H"
#include "potBounds.H"
#include "uniformDimensionedFields.H"
#include "zeroGradientFvPatchFields.H"
#include "sinterbed/cfd/particle_samples.hpp"

#include <cmath>

const Foam::sinterbed::bedMapping::summary& Foam::sinterbed::bedMapping::map
(
    const ::sinterbed::coupling::ParticleBed& bed, const settings& s, const fileName& bedFile
)
{
    const potBounds pot(mesh_);
    measure(bed, pot, bedFile);
    const ::sinterbed::coupling::ParticleSamples samples(bed, s.samplesPerParticle);
    cells_.locate(mesh_, bed, samples, pot);
    summary_.samplesUsed = cells_.perParticle();
    summary_.lost = cells_.lost();
    store(bed, depositSamples(bed, samples), s);
    return summary_;
}

void Foam::sinterbed::bedMapping::measure
(
    const ::sinterbed::coupling::ParticleBed& bed, const potBounds& pot, const fileName& bedFile
)
{
    // The smoothing width is given in Sauter-mean diameters (sum d^3 / sum d^2),
    // the diameter that carries the bed's surface: for a wide size distribution
    // the arithmetic mean is set by the fines (1.5 mm against 3.9 mm for the
    // base case).
    const label n = label(bed.radius.size());
    scalar volume = 0;
    for (label i = 0; i < n; ++i)
    {
        const auto& x = bed.position[i];
        const scalar r = bed.radius[i];
        if (!pot.holds(point(x[0], x[1], x[2]), r))
        {
            FatalErrorInFunction
                << "Particle " << i << " of " << bedFile << " at (" << x[0] << " " << x[1] << " "
                << x[2] << ") lies outside the mesh (wall corners at radius " << pot.cornerRadius
                << " m, z from " << pot.zLo << " to " << pot.zHi << " m): the bed does not fit this pot"
                << exit(FatalError);
        }
        volume += 4.0/3.0*M_PI*r*r*r;
    }
    summary_.particles = n;
    summary_.sauterDiameter = bed.sauterDiameter();
    summary_.solidParticles = volume;
}

Foam::sinterbed::bedMapping::deposit Foam::sinterbed::bedMapping::depositSamples
(
    const ::sinterbed::coupling::ParticleBed& bed, const ::sinterbed::coupling::ParticleSamples& samples
)
{
    const label n = label(bed.radius.size());
    const label nCells = mesh_.nCells();
    deposit raw{scalarField(nCells, 0.0), scalarField(nCells, 0.0), scalarField(nCells, 0.0),
                vectorField(nCells, Zero)};
    const scalar m = samples.perParticle();
    // The granules' sphericities: their range and the bed's mean as the drag's
    // psi dp takes it (the surface-weighted harmonic mean, below; cells without
    // solid take it, which no drag sees there).
    scalar psiMin = 1, psiMax = 0, areaTotal = 0, areaOverPsiTotal = 0;
    for (label i = 0; i < n; ++i)
    {
        const scalar r = bed.radius[i];
        const vector v(bed.velocity[i][0], bed.velocity[i][1], bed.velocity[i][2]);
        // A shaped granule's area is its equal-volume sphere's: dp is then the equal-volume
        // diameter, and the shape enters the drag once, through the sphericity.
        const scalar Vp = 4.0/3.0*M_PI*r*r*r, Ap = 4*M_PI*r*r, psi = samples.sphericity(bed, i);
        psiMin = min(psiMin, psi);
        psiMax = max(psiMax, psi);
        areaTotal += Ap;
        areaOverPsiTotal += Ap/psi;
        for (label k = 0; k < cells_.perParticle(); ++k)
        {
            const label celli = cells_.cell(i, k);
            if (celli < 0) continue;
            raw.solid[celli] += Vp/m;
            raw.area[celli] += Ap/m;
            raw.momentum[celli] += Vp/m*v;
            raw.areaOverPsi[celli] += Ap/psi/m;
        }
    }
    raw.solid /= mesh_.V().field();
    raw.area /= mesh_.V().field();
    raw.areaOverPsi /= mesh_.V().field();
    raw.momentum /= mesh_.V().field();
    summary_.sphericityMin = psiMin;
    summary_.sphericityMax = psiMax;
    summary_.sphericityMean = areaTotal/areaOverPsiTotal;
    return raw;
}

Foam::tmp<Foam::volScalarField> Foam::sinterbed::bedMapping::cellField
(
    const word& name, const dimensionSet& dims, const scalarField& values
) const
{
    tmp<volScalarField> t(new volScalarField(IOobject(name, mesh_.time().timeName(), mesh_), mesh_,
        dimensionedScalar("0", dims, 0), zeroGradientFvPatchScalarField::typeName));
    t.ref().primitiveFieldRef() = values;
    t.ref().correctBoundaryConditions();
    return t;
}

void Foam::sinterbed::bedMapping::store
(
    const ::sinterbed::coupling::ParticleBed& bed, const deposit& raw, const settings& s
)
{
    const scalar dMean = summary_.sauterDiameter;
    const scalar L = s.smoothingWidth*dMean;
    summary_.smoothingLength = L;
    auto spread = [&](const word& name, const dimensionSet& dims, const scalarField& values)
    {
        return scalarField(smoothed(cellField(name, dims, values), L)().primitiveField());
    };
    scalarField solid(spread("solidFractionRaw", dimless, raw.solid));
    scalarField area(spread("specificAreaRaw", dimless/dimLength, raw.area));
    scalarField areaOverPsi(bed.shaped() ? spread("areaOverSphericityRaw", dimless/dimLength, raw.areaOverPsi)
                                         : scalarField(mesh_.nCells(), 0.0));
    vectorField momS(mesh_.nCells(), Zero);
    for (direction d = 0; d < 3; ++d)
    {
        momS.replace(d, spread("momRaw" + Foam::name(d), dimVelocity, raw.momentum.component(d)()));
    }
    // The kernel is isotropic, and at the bed top and the grid the solid
    // fraction drops from about 0.5 to 0: left alone it spreads solid out of
    // the bed into the free gas, the bed's end layers come out looser and the
    // bed's drop hangs on L. So each axial cell layer is given back, after the
    // smoothing, the solid (and the surface, and a shaped bed's surface over
    // sphericity) its deposit put there: the smoothing still evens out the
    // few-particle noise and shapes the wall's radial profile within a layer,
    // while no layer gains or loses solid. The mesh has face planes at the
    // bed's ends, so no layer straddles one. Rescaling layer by layer rather
    // than cutting the kernel's faces at the ends needs no bed height: in
    // two-way mode the bed top moves off the plane the mesh was made for, and
    // the layer totals come from the current deposit wherever the top is.
    // The mapping is R K (R the cells' layer factors), so its transpose, for
    // the drag, is K R (particleForces).
    solidScale_ = scalarField(mesh_.nCells(), 1.0);
    if (L > 0)
    {
        if (!layers_) layers_.reset(new cellLayers(mesh_));
        solidScale_ = layers_->keepTotals(raw.solid, solid);
        solid *= solidScale_;
        momS *= solidScale_;   // the particle velocity keeps the smoothed mom/solid
        area *= layers_->keepTotals(raw.area, area);
        if (bed.shaped()) areaOverPsi *= layers_->keepTotals(raw.areaOverPsi, areaOverPsi);
    }
    summary_.solidDeposited = gSum(raw.solid*mesh_.V().field());
    summary_.solidSmoothed = gSum(solid*mesh_.V().field());

    volScalarField& alpha = mesh_.lookupObjectRef<volScalarField>(bedFields::alphaName);
    volScalarField& dp = mesh_.lookupObjectRef<volScalarField>(bedFields::dpName);
    volScalarField& phi = mesh_.lookupObjectRef<volScalarField>(bedFields::sphericityName);
    volVectorField& Up = mesh_.lookupObjectRef<volVectorField>(bedFields::UpName);
    label floored = 0;
    forAll(alpha, celli)
    {
        const scalar sf = max(solid[celli], 0.0);
        alpha[celli] = 1 - sf;
        if (alpha[celli] < s.alphaMin) { alpha[celli] = s.alphaMin; ++floored; }
        dp[celli] = area[celli] > 1e-9/dMean ? 6*sf/area[celli] : dMean;
        if (!(dp[celli] > 0)) dp[celli] = dMean;
        // The psi of psi dp: with dp = 6 V/A over the cell's equal-volume spheres, the psi for
        // which psi dp is the cell's true volume over surface, sum(A)/sum(A/psi).
        phi[celli] = bed.shaped()
            ? (sf > 1e-6 && areaOverPsi[celli] > 0
               ? min(max(area[celli]/areaOverPsi[celli], summary_.sphericityMin), summary_.sphericityMax)
               : summary_.sphericityMean)
            : s.sphericity;
        Up[celli] = sf > 1e-6 ? momS[celli]/sf : vector::zero;
    }
    for (volScalarField* f : {&alpha, &dp, &phi}) f->correctBoundaryConditions();
    Up.correctBoundaryConditions();
    summary_.floored = returnReduce(floored, sumOp<label>());
    // Tell the solver's bedFields (source registry) that the fields hold a bed.
    if (mesh_.foundObject<uniformDimensionedScalarField>(bedFields::bedMappedName))
    {
        mesh_.lookupObjectRef<uniformDimensionedScalarField>(bedFields::bedMappedName).value() = 1;
    }
}

Foam::vector Foam::sinterbed::bedMapping::particleForces
(
    const ::sinterbed::coupling::ParticleBed& bed, volVectorField& g,
    std::vector<std::array<double, 3>>& force
) const
{
    // Through the transpose of the solid's mapping R K in the volume-weighted
    // inner product: the layer factors R, then the (self-adjoint) kernel K.
    for (direction d = 0; d < 3; ++d)
    {
        tmp<volScalarField> cs = smoothed
        (
            cellField("dragPerSolid" + Foam::name(d), dimForce/dimVolume,
                      g.primitiveField().component(d)()*solidScale_),
            summary_.smoothingLength
        );
        g.primitiveFieldRef().replace(d, cs().primitiveField());
    }
    const label n = label(bed.radius.size());
    const label m = cells_.perParticle();
    force.assign(n, {0, 0, 0});
    vector total = Zero;
    for (label i = 0; i < n; ++i)
    {
        const scalar r = bed.radius[i];
        const scalar vSample = 4.0/3.0*M_PI*r*r*r/m;
        vector F = Zero;
        for (label k = 0; k < m; ++k)
        {
            const label c = cells_.cell(i, k);
            if (c >= 0) F += vSample*g[c];
        }
        force[i] = {F.x(), F.y(), F.z()};
        total += F;
    }
    return total;
}
