#include "sampleCells.H"
#include "volFields.H"

namespace
{

Foam::point samplePoint
(
    const ::sinterbed::coupling::ParticleBed& bed, const ::sinterbed::coupling::ParticleSamples& samples,
    const Foam::sinterbed::potBounds& pot, Foam::label i, Foam::label k
)
{
    const auto q = samples.point(bed, i, k);
    return pot.inside(Foam::point(q[0], q[1], q[2]));
}

} // namespace

void Foam::sinterbed::sampleCells::locate
(
    const fvMesh& mesh, const ::sinterbed::coupling::ParticleBed& bed,
    const ::sinterbed::coupling::ParticleSamples& samples, const potBounds& pot
)
{
    const label n = label(bed.radius.size());
    meshSearch search(mesh);
    const labelList previousCentre(centreCell_.size() == n ? centreCell_ : labelList());
    centreCell_.setSize(n);
    perParticle_ = label(samples.perParticle());
    // setSize keeps a remap's old entries: every sample starts unfound, or one that moved to
    // another processor would still be deposited here too.
    cell_.setSize(n*perParticle_);
    cell_ = -1;
    lost_ = 0;
    for (label i = 0; i < n; ++i)
    {
        const auto& x = bed.position[i];
        const point c(x[0], x[1], x[2]);
        // A moved bed: walk from the particle's previous cell (it moved little).
        centreCell_[i] = previousCentre.size() && previousCentre[i] >= 0
            ? search.findCell(pot.inside(c), previousCentre[i], false) : -1;
        if (centreCell_[i] < 0) centreCell_[i] = search.findCell(pot.inside(c), -1, true);
        label seed = centreCell_[i];
        for (label k = 0; k < perParticle_; ++k)
        {
            const label celli = search.findCell(samplePoint(bed, samples, pot, i, k), seed, true);
            if (celli < 0) continue;  // on another processor, or missed (claimMissed)
            cell_[i*perParticle_ + k] = celli;
            seed = celli;
        }
    }
    claimMissed(mesh, search, bed, samples, pot);
}

void Foam::sinterbed::sampleCells::claimMissed
(
    const fvMesh& mesh, const meshSearch& search, const ::sinterbed::coupling::ParticleBed& bed,
    const ::sinterbed::coupling::ParticleSamples& samples, const potBounds& pot
)
{
    // max(): a size GCC can see is non-negative (else it warns on new bool[n])
    List<bool> found(max(label(0), cell_.size()));
    forAll(found, j) found[j] = cell_[j] >= 0;
    Pstream::listCombineGather(found, orEqOp<bool>());
    Pstream::listCombineScatter(found);
    DynamicList<label> missed;
    forAll(found, j) if (!found[j]) missed.append(j);
    List<scalar> dist(missed.size(), GREAT);
    labelList nearest(missed.size(), -1);
    forAll(missed, q)
    {
        const point p = samplePoint(bed, samples, pot, missed[q]/perParticle_, missed[q] % perParticle_);
        nearest[q] = search.findNearestCell(p, -1, true);
        if (nearest[q] >= 0) dist[q] = magSqr(mesh.C()[nearest[q]] - p);
    }
    List<scalar> best(dist);
    Pstream::listCombineGather(best, minEqOp<scalar>());
    Pstream::listCombineScatter(best);
    // Ties: the lowest processor number wins.
    labelList owner(missed.size(), Pstream::nProcs());
    forAll(missed, q) if (nearest[q] >= 0 && dist[q] == best[q]) owner[q] = Pstream::myProcNo();
    Pstream::listCombineGather(owner, minEqOp<label>());
    Pstream::listCombineScatter(owner);
    forAll(missed, q)
    {
        if (owner[q] == Pstream::myProcNo()) cell_[missed[q]] = nearest[q];
        else if (owner[q] == Pstream::nProcs()) ++lost_;
    }
}
