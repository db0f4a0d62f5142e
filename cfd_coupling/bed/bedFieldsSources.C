// bedFields' sources that take the fields from elsewhere: the case's 0/
// folder (fields) or a coupling function object (registry); and the table
// that selects a source by name.
#include "bedFields.H"
#include "zeroGradientFvPatchFields.H"
#include "uniformDimensionedFields.H"
#include "functionObject.H"

const Foam::sinterbed::bedFields::sourceEntry Foam::sinterbed::bedFields::sources_[3] =
{
    {"prescribed", source::prescribed, &bedFields::buildPrescribed},
    {"fields", source::fields, &bedFields::readFromCase},
    {"registry", source::registry, &bedFields::createForRegistry}
};

Foam::IOobject Foam::sinterbed::bedFields::fieldIO(const word& name, bool read) const
{
    return IOobject
    (
        name,
        mesh_.time().timeName(),
        mesh_,
        read ? IOobject::MUST_READ : IOobject::NO_READ,
        IOobject::AUTO_WRITE
    );
}

void Foam::sinterbed::bedFields::createForRegistry()
{
    // Post-processing a finished run: the bed the run mapped is in the time
    // folder (the fields are written at every write), moved or not; a coupling
    // loaded afterwards may map it again.
    bool written = functionObject::postProcess;
    for (const word& name : {alphaName, dpName, sphericityName})
    {
        written = written && fieldIO(name, true).typeHeaderOk<volScalarField>(true);
    }
    written = written && fieldIO(UpName, true).typeHeaderOk<volVectorField>(true);
    if (written)
    {
        alphaPtr_.reset(new volScalarField(fieldIO(alphaName, true), mesh_));
        dpPtr_.reset(new volScalarField(fieldIO(dpName, true), mesh_));
        sphericityPtr_.reset(new volScalarField(fieldIO(sphericityName, true), mesh_));
        UpPtr_.reset(new volVectorField(fieldIO(UpName, true), mesh_));
        Info<< "Bed fields (source registry) as the run wrote them at time "
            << mesh_.time().timeName() << endl;
    }
    else
    {
        // Registered empty (gas-only) fields for a coupling function object to
        // fill; it finds them by name. Written at write times for inspection.
        alphaPtr_.reset(new volScalarField(fieldIO(alphaName, false), mesh_,
            dimensionedScalar("one", dimless, 1), zeroGradientFvPatchScalarField::typeName));
        dpPtr_.reset(new volScalarField(fieldIO(dpName, false), mesh_,
            dimensionedScalar("d", dimLength, 1e-3), zeroGradientFvPatchScalarField::typeName));
        sphericityPtr_.reset(new volScalarField(fieldIO(sphericityName, false), mesh_,
            dimensionedScalar("one", dimless, 1), zeroGradientFvPatchScalarField::typeName));
        UpPtr_.reset(new volVectorField(fieldIO(UpName, false), mesh_,
            dimensionedVector("zero", dimVelocity, Zero), zeroGradientFvPatchVectorField::typeName));
    }
    // Set to 1 by the coupling once it has mapped a bed. OpenFOAM turns an error
    // raised while a function object loads into a warning and runs on without
    // it, which here would be a silent gas-only "bed": requireMapped() stops instead.
    // (Stored in the registry: post-processing several times finds it there.)
    const scalar mapped = written ? 1 : 0;
    if (mesh_.foundObject<uniformDimensionedScalarField>(bedMappedName))
    {
        mesh_.lookupObjectRef<uniformDimensionedScalarField>(bedMappedName).value() = mapped;
    }
    else
    {
        auto* flag = new uniformDimensionedScalarField
        (
            IOobject(bedMappedName, mesh_.time().timeName(), mesh_, IOobject::NO_READ, IOobject::NO_WRITE),
            dimensionedScalar(bedMappedName, dimless, mapped)
        );
        flag->store();
    }
}

void Foam::sinterbed::bedFields::readFromCase()
{
    for (const word& name : {alphaName, dpName, sphericityName, UpName})
    {
        IOobject io(fieldIO(name, true));
        if (!io.typeHeaderOk<volScalarField>(false) && !io.typeHeaderOk<volVectorField>(false))
        {
            FatalErrorInFunction
                << "Field " << name << " is missing from " << mesh_.time().timeName()
                << "/: with source fields, bedProperties requires the fields "
                << alphaName << ", " << dpName << ", " << sphericityName << " and "
                << UpName << " there" << exit(FatalError);
        }
    }
    alphaPtr_.reset(new volScalarField(fieldIO(alphaName, true), mesh_));
    dpPtr_.reset(new volScalarField(fieldIO(dpName, true), mesh_));
    sphericityPtr_.reset(new volScalarField(fieldIO(sphericityName, true), mesh_));
    UpPtr_.reset(new volVectorField(fieldIO(UpName, true), mesh_));
    IOobject fracIO(fieldIO(bedFractionName, true));
    if (fracIO.typeHeaderOk<volScalarField>(false))
    {
        bedFractionPtr_.reset(new volScalarField(fracIO, mesh_));
    }
}
