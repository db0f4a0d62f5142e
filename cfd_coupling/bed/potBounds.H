/*---------------------------------------------------------------------------*\
Struct
    Foam::sinterbed::potBounds

Description
    Where a DEM bed's points may lie in the pot mesh. The mesh's side wall is
    a polygon: its facets' centres lie inside the pot's circle and its corners
    just outside it (the case generator keeps the polygon's area the pot's).
    A fine resting on the pot wall can therefore have its centre outside the
    polygon and still be in the pot; its sub-particle samples are pulled onto
    the polygon's inscribed circle, so no solid volume is lost at the wall.

\*---------------------------------------------------------------------------*/
#ifndef sinterbed_potBounds_H
#define sinterbed_potBounds_H

#include "fvMesh.H"

namespace Foam
{
namespace sinterbed
{

struct potBounds
{
    scalar inscribedRadius = GREAT;  // of the wall polygon, a hair inside it
    scalar cornerRadius = 0;         // of the polygon's corners
    scalar zLo = 0, zHi = 0;         // the mesh's height range, a hair inside it

    //- The side wall of a pot mesh (its near-vertical wall faces), over all processors.
    explicit potBounds(const fvMesh& mesh);

    //- p moved radially onto the inscribed circle where it lies beyond it,
    //  and into the height range.
    point inside(point p) const
    {
        const scalar r = Foam::sqrt(sqr(p.x()) + sqr(p.y()));
        if (r > inscribedRadius) { p.x() *= inscribedRadius/r; p.y() *= inscribedRadius/r; }
        p.z() = min(max(p.z(), zLo), zHi);
        return p;
    }

    //- Whether a particle of radius r centred at x lies in the pot.
    bool holds(const point& x, scalar r) const
    {
        return !(Foam::sqrt(sqr(x.x()) + sqr(x.y())) > cornerRadius*(1 + 1e-9) + r
              || x.z() < zLo - r || x.z() > zHi + r);
    }
};

} // namespace sinterbed
} // namespace Foam

#endif
