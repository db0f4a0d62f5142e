/*---------------------------------------------------------------------------*\
Class
    Foam::sinterbed::bedMapping

Description
    A DEM bed mapped onto a pot mesh: from a particle bed it fills the bed
    fields the solver has registered,

        alpha.air     1 - solid fraction, floored at alphaMin
        dp            local Sauter diameter 6 V_s/A_s (of equal-volume spheres)
        sphericity    a shaped bed's: each cell's surface-weighted harmonic mean
                      sum(A)/sum(A/psi) of the granules in it (A their
                      equal-volume spheres' surfaces), the psi for which psi dp
                      is the cell's volume over true surface; a bed of spheres:
                      the `sphericity` setting, the shape those spheres stand for
        U.particles   volume-weighted particle velocity

    and carries the gas's drag back to the particles through the transpose
    of the same mapping.

    Volume fraction. Each particle is split into samplesPerParticle
    equal-volume points (ParticleSamples), and each point deposits V_p/M in
    the cell that holds it (sampleCells; points beyond the polygonal wall are
    pulled inside it, potBounds). The deposited fields are smoothed by the
    screened-Poisson kernel with L = smoothingWidth x the bed's Sauter-mean
    diameter (bedSmoothing), and each axial cell layer is then scaled back to
    the solid (and surface) its deposit put there (cellLayers), so that no
    solid crosses the bed top or the grid.

    Drag. Given the force per unit solid volume of each cell, g, the
    transpose of the solid's mapping (the layer factors, then the
    self-adjoint kernel) smooths it and each sample takes g at its cell
    times its volume, so the particles' forces sum to the gas-side exchange
    force.

\*---------------------------------------------------------------------------*/
#ifndef sinterbed_bedMapping_H
#define sinterbed_bedMapping_H

#include "fvMesh.H"
#include "volFields.H"
#include "sampleCells.H"
#include "bedSmoothing.H"
#include "autoPtr.H"
#include "sinterbed/cfd/particle_bed.hpp"

#include <array>
#include <vector>

namespace Foam
{
namespace sinterbed
{

class bedMapping
{
public:
    struct settings
    {
        label samplesPerParticle = 64;
        scalar smoothingWidth = 1;   // Sauter-mean diameters
        scalar sphericity = 1;       // a bed of spheres: the shape they stand for
        scalar alphaMin = 0.1;       // floor of the fluid fraction
    };

    //- What the last map() found (global values on every processor).
    struct summary
    {
        label particles = 0;
        scalar solidParticles = 0;   // m3, the particles' own volume
        scalar solidDeposited = 0;   // m3, on the cells before smoothing
        scalar solidSmoothed = 0;    // m3, after
        label samplesUsed = 0;       // per particle
        scalar sauterDiameter = 0;
        scalar smoothingLength = 0;
        label floored = 0;           // cells at alphaMin
        // a shaped bed's: range and surface-weighted harmonic mean
        scalar sphericityMin = 1, sphericityMax = 0, sphericityMean = 1;
        label lost = 0;              // samples no processor holds
    };

private:
    // The deposited (unsmoothed) values per unit cell volume.
    struct deposit
    {
        scalarField solid;        // solid fraction
        scalarField area;         // specific surface [1/m]
        scalarField areaOverPsi;  // specific surface over sphericity [1/m]
        vectorField momentum;     // particle velocity times solid fraction
    };

    const fvMesh& mesh_;
    sampleCells cells_;
    summary summary_;
    autoPtr<cellLayers> layers_;   // built at the first smoothed map
    scalarField solidScale_;       // the last map's per-cell layer factors of the solid

    void measure
    (
        const ::sinterbed::coupling::ParticleBed& bed, const potBounds& pot, const fileName& bedFile
    );
    deposit depositSamples
    (
        const ::sinterbed::coupling::ParticleBed& bed, const ::sinterbed::coupling::ParticleSamples& samples
    );
    void store(const ::sinterbed::coupling::ParticleBed& bed, const deposit& raw, const settings& s);
    tmp<volScalarField> cellField(const word& name, const dimensionSet& dims, const scalarField& values) const;

public:
    explicit bedMapping(const fvMesh& mesh) : mesh_(mesh) {}

    //- Map `bed` into the registered bed fields; FatalError for a particle
    //  outside the mesh (naming it and `bedFile`).
    const summary& map
    (
        const ::sinterbed::coupling::ParticleBed& bed, const settings& s, const fileName& bedFile
    );

    const summary& last() const { return summary_; }

    //- Each particle's drag (this processor's share of it) from the cell
    //  force per unit solid volume g, which is smoothed in place; returns
    //  the sum over this processor's share. `bed` is the one last mapped.
    vector particleForces
    (
        const ::sinterbed::coupling::ParticleBed& bed, volVectorField& g,
        std::vector<std::array<double, 3>>& force
    ) const;
};

} // namespace sinterbed
} // namespace Foam

#endif
