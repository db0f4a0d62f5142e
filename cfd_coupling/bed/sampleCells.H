/*---------------------------------------------------------------------------*\
Class
    Foam::sinterbed::sampleCells

Description
    The mesh cell of every sub-particle sample of a DEM bed, on this
    processor: -1 where the sample lies on another processor's cells. Each
    sample is held by exactly one processor: samples inside the pot that no
    processor's cell test takes (warped cells next to the curved wall) go to
    the processor with the nearest cell centre, the lowest-numbered on a tie.
    A bed of the same particles, moved, is located again from each particle's
    previous centre cell, a short walk where a full search is not.

\*---------------------------------------------------------------------------*/
#ifndef sinterbed_sampleCells_H
#define sinterbed_sampleCells_H

#include "fvMesh.H"
#include "meshSearch.H"
#include "potBounds.H"
#include "sinterbed/cfd/particle_samples.hpp"

namespace Foam
{
namespace sinterbed
{

class sampleCells
{
    labelList centreCell_;  // cell of each particle centre on this processor, -1 elsewhere
    labelList cell_;        // cell of each sample here (n x m), -1 elsewhere
    label perParticle_ = 0; // m, the samples per particle actually used
    label lost_ = 0;        // samples inside the pot that no processor has a cell for

    void claimMissed
    (
        const fvMesh& mesh, const meshSearch& search, const ::sinterbed::coupling::ParticleBed& bed,
        const ::sinterbed::coupling::ParticleSamples& samples, const potBounds& pot
    );

public:
    //- Every sample of `bed` as `samples` spreads its particles, moved inside the pot.
    void locate
    (
        const fvMesh& mesh, const ::sinterbed::coupling::ParticleBed& bed,
        const ::sinterbed::coupling::ParticleSamples& samples, const potBounds& pot
    );

    label perParticle() const { return perParticle_; }
    //- The cell of sample k of particle i here, -1 where another processor holds it
    label cell(label i, label k) const { return cell_[i*perParticle_ + k]; }
    //- Samples no processor holds (over all processors; 0 on a sound mesh)
    label lost() const { return lost_; }
};

} // namespace sinterbed
} // namespace Foam

#endif
