// bedFields' prescribed source: a uniform bed between bedBottom and bedTop,
// optionally looser near the wall, from bedProperties' `prescribed` dictionary.
#include "bedFields.H"
#include "subCellSamples.H"
#include "wallFaceIndex.H"
#include "zeroGradientFvPatchFields.H"

void Foam::sinterbed::bedFields::buildPrescribed()
{
    const prescribedBed bed(readPrescribed());
    alphaPtr_.reset(new volScalarField(fieldIO(alphaName, false), mesh_,
        dimensionedScalar("zero", dimless, 1), zeroGradientFvPatchScalarField::typeName));
    dpPtr_.reset(new volScalarField(fieldIO(dpName, false), mesh_,
        dimensionedScalar("zero", dimLength, bed.diameter), zeroGradientFvPatchScalarField::typeName));
    sphericityPtr_.reset(new volScalarField(fieldIO(sphericityName, false), mesh_,
        dimensionedScalar("zero", dimless, bed.sphericity), zeroGradientFvPatchScalarField::typeName));
    UpPtr_.reset(new volVectorField(fieldIO(UpName, false), mesh_,
        dimensionedVector("zero", dimVelocity, Zero), zeroGradientFvPatchVectorField::typeName));
    bedFractionPtr_.reset(new volScalarField(fieldIO(bedFractionName, false), mesh_,
        dimensionedScalar("zero", dimless, 0), zeroGradientFvPatchScalarField::typeName));
    fillPrescribed(bed);

    const scalarField& alpha = alphaPtr_->primitiveField();
    Info<< "Prescribed bed: porosity " << bed.porosity << " (" << bed.profile << " radial profile), d = "
        << bed.diameter << " m, sphericity " << bed.sphericity << ", from z = " << bedBottom_
        << " to " << bedTop_ << " m; cell porosity range " << gMin(alpha) << " .. "
        << gMax(alpha) << endl;
}

Foam::sinterbed::bedFields::prescribedBed Foam::sinterbed::bedFields::readPrescribed() const
{
    const dictionary& dict = subDict("prescribed");
    prescribedBed bed;
    bed.porosity = rangeEntry(dict, "porosity", 0, true, 1);
    bed.diameter = rangeEntry(dict, "diameter", 0, true, GREAT);
    bed.sphericity = rangeEntry(dict, "sphericity", 0, true, 1);
    bed.profile = dict.getOrDefault<word>("radialProfile", "none");
    bed.wallPorosity = bed.porosity;
    if (bed.profile == "exponential")
    {
        // alpha(r) = alpha_core + (alpha_wall - alpha_core) exp(-(R - r)/lambda)
        bed.wallPorosity = rangeEntry(dict, "wallPorosity", 0, true, 1);
        bed.decayLength = rangeEntry(dict, "decayLength", 0, true, GREAT);
        // Not used (the profile runs from the mesh's own wall), but a pot
        // radius out of range is a broken case.
        rangeEntry(dict, "potRadius", 0, true, GREAT);
    }
    else if (bed.profile != "none")
    {
        FatalIOErrorInFunction(dict)
            << "radialProfile " << bed.profile << " is not allowed; valid values: none, exponential"
            << exit(FatalIOError);
    }
    return bed;
}

void Foam::sinterbed::bedFields::fillPrescribed(const prescribedBed& bed)
{
    // The profile is a function of the distance to the mesh's own wall
    // faces, not of R - r: a coarse O-grid's wall is a polygon inside the
    // circle, and measuring from the circle would cut the loosest layer off.
    const bool profile = bed.profile != "none";
    const wallFaceIndex walls(mesh_);
    std::vector<label> nearFaces;
    auto bedPorosity = [&](const point& x)
    {
        if (!profile) return bed.porosity;
        return bed.porosity
             + (bed.wallPorosity - bed.porosity)*Foam::exp(-walls.distance(x, nearFaces)/bed.decayLength);
    };

    subPorosity_.setSize(mesh_.nCells());
    // Bed fraction of each cell from its height range (the pot mesh is made
    // of prisms along z, for which this is exact).
    const pointField& pts = mesh_.points();
    scalarField& alpha = alphaPtr_->primitiveFieldRef();
    scalarField& frac = bedFractionPtr_->primitiveFieldRef();
    forAll(alpha, celli)
    {
        scalar zmin = GREAT, zmax = -GREAT;
        for (const label pointi : mesh_.cellPoints()[celli])
        {
            zmin = min(zmin, pts[pointi].z());
            zmax = max(zmax, pts[pointi].z());
        }
        const scalar overlap = max(0.0, min(zmax, bedTop_) - max(zmin, bedBottom_));
        frac[celli] = min(1.0, overlap/(zmax - zmin));
        if (frac[celli] > 0)
        {
            if (profile) nearFaces = walls.nearest(mesh_.C()[celli], 6);
            // Cells the profile varies across get one level of refinement (8 x).
            auto samples = cellSamples(mesh_, celli, bedPorosity, 0);
            const auto [cLo, cHi] = std::minmax_element(samples.begin(), samples.end(),
                [](const auto& x, const auto& y) { return x.second < y.second; });
            if (cHi->second - cLo->second > 1e-9)
            {
                samples = cellSamples(mesh_, celli, bedPorosity, 1);
            }
            scalar alphaBed = 0, lo = GREAT, hi = -GREAT;
            for (const auto& [w, v] : samples)
            {
                alphaBed += w*v;
                lo = min(lo, v);
                hi = max(hi, v);
            }
            alpha[celli] = frac[celli]*alphaBed + (1 - frac[celli]);
            if (hi - lo > 1e-6*alphaBed)
            {
                subPorosity_[celli] = groupedQuantiles(samples, nSubGroups);
            }
        }
    }
    for (auto* f : {alphaPtr_.get(), bedFractionPtr_.get()}) f->correctBoundaryConditions();
}
