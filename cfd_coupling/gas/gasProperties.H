/*---------------------------------------------------------------------------*\
Class
    Foam::sinterbed::gasProperties

Description
    Air for the pot-grate solver, read from constant/gasProperties.

    The gas is solved as incompressible and isothermal. Suction in a pot
    grate is about 10 % of atmospheric pressure, so the density is taken at
    the mean bed pressure, updated every iteration from the current solution:
    p_ambient + (p_top + p_bottom)/2 - p_mouth, where p_mouth is the mean
    pressure on the pot mouth (mouthPatch): a pot grate sucks the air in at
    ambient pressure through its open top, whatever the case fixes at its
    outlet. (A velocity-driven case fixes p = 0 at the outlet, so its mouth
    sits at +dP: taken as is, the gas would be a blower's, denser by
    dP/p_ambient, +11 % at 11 kPa: +9 % on the pressure drop of the full
    3 mm bead bed at 1.41 m/s, 10,880 against 9,959 Pa.) The error this leaves is the density
    variation along the bed, +-5 %, which shifts the inertial part of the
    pressure drop by well under 1 % to first order because its mean is
    right.

    Entries:
        temperature      293.15;          // K, > 0
        ambientPressure  101325;          // Pa, > 0 (pressure at the pot mouth)
        density          meanBedPressure; // meanBedPressure | constant
        rho              1.2;             // kg/m3, only with density constant
        viscosity        Sutherland;      // Sutherland | constant
        mu               1.8e-5;          // Pa s, only with viscosity constant
        effectiveViscosityFactor 1;       // mu_eff/mu for the Brinkman wall shear, > 0
        mouthPatch       top;             // the patch open to the ambient air (default top)

\*---------------------------------------------------------------------------*/
#ifndef sinterbed_gasProperties_H
#define sinterbed_gasProperties_H

#include "IOdictionary.H"
#include "fvMesh.H"
#include "volFields.H"

namespace Foam
{
namespace sinterbed
{

class gasProperties
:
    public IOdictionary
{
    scalar temperature_;
    scalar ambientPressure_;
    bool densityFromBedPressure_;
    scalar rho_;
    scalar mu_;
    scalar effectiveViscosityFactor_;
    word mouthPatch_;
    label mouthPatchID_;

    scalar positiveEntry(const word& key) const;

public:
    explicit gasProperties(const fvMesh& mesh);

    //- Re-evaluate the density at the given mean gauge pressure [Pa],
    //  relative to the ambient pressure at the pot mouth.
    void updateDensity(scalar meanGaugePressure);
    //- Area-weighted mean of p on the mouth patch [Pa].
    scalar mouthPressure(const volScalarField& p) const;

    scalar rho() const { return rho_; }
    scalar mu() const { return mu_; }
    scalar muEff() const { return effectiveViscosityFactor_*mu_; }
    scalar temperature() const { return temperature_; }
    scalar ambientPressure() const { return ambientPressure_; }
    bool densityFromBedPressure() const { return densityFromBedPressure_; }
};

} // namespace sinterbed
} // namespace Foam

#endif
