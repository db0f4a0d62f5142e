/*---------------------------------------------------------------------------*\
Function
    Foam::sinterbed::smoothed

Description
    The screened-Poisson kernel that spreads a DEM bed's deposited cell
    values over a few particle diameters:
        (1 - L^2 lap) f_s = f_raw
    with the fields' own (zero-gradient) walls, so the face fluxes of the
    Laplacian cancel and the volume integral of f is kept exactly. The
    kernel is self-adjoint in the volume-weighted inner product, so the same
    call also carries the drag back to the particles (the transpose of the
    mapping). L <= 0 returns a copy of raw.

\*---------------------------------------------------------------------------*/
#ifndef sinterbed_bedSmoothing_H
#define sinterbed_bedSmoothing_H

#include "volFields.H"

namespace Foam
{
namespace sinterbed
{

tmp<volScalarField> smoothed(const volScalarField& raw, scalar L);

} // namespace sinterbed
} // namespace Foam

#endif
