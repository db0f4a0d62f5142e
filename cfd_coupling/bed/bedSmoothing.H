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

Class
    Foam::sinterbed::cellLayers

Description
    The axial cell layers of a pot mesh (cells between the same two
    horizontal face planes), numbered the same on every processor, and the
    per-layer rescaling that gives a smoothed field back the volume integral
    its deposit had in each layer (see bedMapping). FatalError, naming the
    cell, for a mesh whose cells do not stack in flat layers.

\*---------------------------------------------------------------------------*/
#ifndef sinterbed_bedSmoothing_H
#define sinterbed_bedSmoothing_H

#include "fvMesh.H"
#include "volFields.H"

namespace Foam
{
namespace sinterbed
{

tmp<volScalarField> smoothed(const volScalarField& raw, scalar L);

class cellLayers
{
    const fvMesh& mesh_;
    labelList layer_;     // each cell's layer, 0 at the bottom
    label nLayers_ = 0;

    //- Global volume integral of f over each layer.
    scalarField integrals(const scalarField& f) const;

public:
    explicit cellLayers(const fvMesh& mesh);

    label size() const { return nLayers_; }

    //- Per cell, the factor that scales `smooth` in each layer to the
    //  integral `raw` has there: 0 in a layer raw leaves empty, 1 where
    //  neither holds anything.
    scalarField keepTotals(const scalarField& raw, const scalarField& smooth) const;
};

} // namespace sinterbed
} // namespace Foam

#endif
