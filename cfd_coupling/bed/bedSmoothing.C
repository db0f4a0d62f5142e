#include "bedSmoothing.H"
#include "fvm.H"

#include <algorithm>

Foam::tmp<Foam::volScalarField> Foam::sinterbed::smoothed(const volScalarField& raw, scalar L)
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
    // Solved to round-off: the kept total is the point of the kernel.
    dictionary solverDict;
    solverDict.add("solver", "PCG");
    solverDict.add("preconditioner", "DIC");
    solverDict.add("tolerance", 1e-14);
    solverDict.add("relTol", 0.0);
    eqn.solve(solverDict);
    return tf;
}

namespace
{

// Sorted values with those closer than tol merged.
Foam::scalarList merged(Foam::scalarList z, Foam::scalar tol)
{
    std::sort(z.begin(), z.end());
    Foam::DynamicList<Foam::scalar> out;
    for (const Foam::scalar v : z)
    {
        if (out.empty() || v - out.last() > tol) out.append(v);
    }
    return Foam::scalarList(std::move(out));
}

Foam::label level(const Foam::scalarList& levels, Foam::scalar z, Foam::scalar tol)
{
    const auto it = std::lower_bound(levels.begin(), levels.end(), z - tol);
    return it != levels.end() && *it - z <= tol ? Foam::label(it - levels.begin()) : -1;
}

} // namespace

Foam::sinterbed::cellLayers::cellLayers(const fvMesh& mesh)
:
    mesh_(mesh),
    layer_(mesh.nCells(), -1)
{
    // Each cell's lower and upper z; the planes of all processors merged, so
    // that a layer has one number everywhere.
    const pointField& pts = mesh.points();
    const labelListList& cellPts = mesh.cellPoints();
    scalarField zLo(mesh.nCells(), GREAT), zHi(mesh.nCells(), -GREAT);
    forAll(cellPts, c)
    {
        for (const label p : cellPts[c])
        {
            zLo[c] = min(zLo[c], pts[p].z());
            zHi[c] = max(zHi[c], pts[p].z());
        }
    }
    const scalar tol = 1e-9*mag(mesh.bounds().span());
    scalarList local(2*mesh.nCells());
    forAll(zLo, c)
    {
        local[2*c] = zLo[c];
        local[2*c + 1] = zHi[c];
    }
    List<scalarList> all(Pstream::nProcs());
    all[Pstream::myProcNo()] = merged(local, tol);
    Pstream::gatherList(all);
    Pstream::scatterList(all);
    DynamicList<scalar> every;
    for (const scalarList& l : all) every.append(l);
    const scalarList levels = merged(scalarList(std::move(every)), tol);
    nLayers_ = max(levels.size() - 1, 0);
    forAll(layer_, c)
    {
        const label lo = level(levels, zLo[c], tol), hi = level(levels, zHi[c], tol);
        if (lo < 0 || hi != lo + 1)
        {
            FatalErrorInFunction
                << "Cell " << c << " (z from " << zLo[c] << " to " << zHi[c] << " m) spans "
                << (hi - lo) << " of the mesh's axial cell layers (" << nLayers_ << " layers between "
                << levels.size() << " face planes): the bed mapping keeps the deposited solid of each "
                << "axial layer through the smoothing and needs a mesh of flat axial layers (the "
                << "generated pot mesh); smoothingWidth 0 maps the bed without smoothing"
                << exit(FatalError);
        }
        layer_[c] = lo;
    }
}

Foam::scalarField Foam::sinterbed::cellLayers::integrals(const scalarField& f) const
{
    scalarField sums(nLayers_, 0.0);
    const scalarField& V = mesh_.V().field();
    forAll(layer_, c) sums[layer_[c]] += f[c]*V[c];
    Pstream::listCombineGather(sums, plusEqOp<scalar>());
    Pstream::listCombineScatter(sums);
    return sums;
}

Foam::scalarField Foam::sinterbed::cellLayers::keepTotals
(
    const scalarField& raw, const scalarField& smooth
) const
{
    const scalarField deposited(integrals(raw)), spread(integrals(smooth));
    scalarField layerFactor(nLayers_, 1.0);
    forAll(layerFactor, k)
    {
        if (spread[k] > 0) layerFactor[k] = deposited[k]/spread[k];
    }
    scalarField factor(layer_.size());
    forAll(factor, c) factor[c] = layerFactor[layer_[c]];
    return factor;
}
