#include "gasProperties.H"
#include "sinterbed/cfd/air_properties.hpp"
#include "surfaceFields.H"

Foam::scalar Foam::sinterbed::gasProperties::positiveEntry(const word& key) const
{
    const scalar value = get<scalar>(key);
    if (!(value > 0))
    {
        FatalIOErrorInFunction(*this)
            << "Entry " << key << " = " << value << " is not allowed: it must be > 0"
            << exit(FatalIOError);
    }
    return value;
}

Foam::sinterbed::gasProperties::gasProperties(const fvMesh& mesh)
:
    IOdictionary
    (
        IOobject
        (
            "gasProperties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ_IF_MODIFIED,
            IOobject::NO_WRITE
        )
    ),
    temperature_(positiveEntry("temperature")),
    ambientPressure_(positiveEntry("ambientPressure")),
    densityFromBedPressure_(true),
    rho_(0),
    mu_(0),
    effectiveViscosityFactor_(getOrDefault<scalar>("effectiveViscosityFactor", 1)),
    mouthPatch_(getOrDefault<word>("mouthPatch", "top")),
    mouthPatchID_(mesh.boundaryMesh().findPatchID(mouthPatch_))
{
    if (mouthPatchID_ < 0)
    {
        FatalIOErrorInFunction(*this)
            << "mouthPatch " << mouthPatch_ << " is not allowed: no such patch; valid "
            << "patches: " << mesh.boundaryMesh().names() << exit(FatalIOError);
    }
    const word densityModel(get<word>("density"));
    if (densityModel == "constant")
    {
        densityFromBedPressure_ = false;
        rho_ = positiveEntry("rho");
    }
    else if (densityModel == "meanBedPressure")
    {
        rho_ = ::sinterbed::gas::idealGasDensity(ambientPressure_, temperature_);
    }
    else
    {
        FatalIOErrorInFunction(*this)
            << "density " << densityModel << " is not allowed; valid values: "
            << "meanBedPressure, constant" << exit(FatalIOError);
    }

    const word viscosityModel(get<word>("viscosity"));
    if (viscosityModel == "constant")
    {
        mu_ = positiveEntry("mu");
    }
    else if (viscosityModel == "Sutherland")
    {
        mu_ = ::sinterbed::gas::sutherlandViscosity(temperature_);
    }
    else
    {
        FatalIOErrorInFunction(*this)
            << "viscosity " << viscosityModel << " is not allowed; valid values: "
            << "Sutherland, constant" << exit(FatalIOError);
    }
    if (!(effectiveViscosityFactor_ > 0))
    {
        FatalIOErrorInFunction(*this)
            << "Entry effectiveViscosityFactor = " << effectiveViscosityFactor_
            << " is not allowed: it must be > 0" << exit(FatalIOError);
    }
    Info<< "Gas: air at " << temperature_ << " K, mu = " << mu_ << " Pa s, rho = "
        << rho_ << " kg/m3 (" << densityModel << ")" << endl;
}

void Foam::sinterbed::gasProperties::updateDensity(scalar meanGaugePressure)
{
    if (!densityFromBedPressure_) return;
    const scalar pAbs = ambientPressure_ + meanGaugePressure;
    if (!(pAbs > 0))
    {
        FatalErrorInFunction
            << "Mean absolute bed pressure " << pAbs << " Pa is not positive: the "
            << "suction exceeds the ambient pressure " << ambientPressure_ << " Pa"
            << exit(FatalError);
    }
    rho_ = ::sinterbed::gas::idealGasDensity(pAbs, temperature_);
}


Foam::scalar Foam::sinterbed::gasProperties::mouthPressure(const volScalarField& p) const
{
    const scalarField& magSf = p.mesh().magSf().boundaryField()[mouthPatchID_];
    const scalar area = gSum(magSf);
    return area > VSMALL ? gSum(p.boundaryField()[mouthPatchID_]*magSf)/area : 0;
}
