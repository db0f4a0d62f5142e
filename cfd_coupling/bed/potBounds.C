#include "potBounds.H"
#include "wallPolyPatch.H"

Foam::sinterbed::potBounds::potBounds(const fvMesh& mesh)
{
    for (const polyPatch& pp : mesh.boundaryMesh())
    {
        if (!isA<wallPolyPatch>(pp)) continue;
        forAll(pp, i)
        {
            // Horizontal wall faces (a closed bottom or top) are not the side wall.
            const vector nf = pp.faceAreas()[i]/mag(pp.faceAreas()[i]);
            if (mag(nf.z()) > 0.5) continue;
            const point& c = pp.faceCentres()[i];
            inscribedRadius = min(inscribedRadius, Foam::sqrt(sqr(c.x()) + sqr(c.y())));
            for (const label pi : pp[i])
            {
                const point& q = mesh.points()[pi];
                cornerRadius = max(cornerRadius, Foam::sqrt(sqr(q.x()) + sqr(q.y())));
            }
        }
    }
    reduce(inscribedRadius, minOp<scalar>());
    reduce(cornerRadius, maxOp<scalar>());
    // Pulled a hair inside, so that a sample on the circle is inside a cell.
    inscribedRadius *= 1 - 1e-9;
    const boundBox bb(mesh.points(), true);
    zLo = bb.min().z() + 1e-9*bb.mag();
    zHi = bb.max().z() - 1e-9*bb.mag();
}
