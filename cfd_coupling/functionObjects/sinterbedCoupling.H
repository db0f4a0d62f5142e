/*---------------------------------------------------------------------------*\
Class
    Foam::functionObjects::sinterbedCoupling

Description
    The link between a DEM bed and packedBedFoam (bedProperties source
    registry). At construction it reads the packed bed (HDF5, schema
    sinterbed-bed/1) and fills the registered bed fields the solver looks up:

        alpha.air     1 - solid fraction
        dp            local Sauter diameter 6 V_s/A_s (of equal-volume spheres)
        sphericity    a shaped bed's: each cell's surface-weighted harmonic mean
                      sum(A)/sum(A/psi) of the granules in it (A their
                      equal-volume spheres' surfaces), the psi for which psi dp
                      is the cell's volume over true surface; a bed of spheres:
                      `sphericity` (default 1), the shape those spheres stand for
        U.particles   volume-weighted particle velocity

    Volume fraction. Each particle is split into `samplesPerParticle`
    equal-volume points (a sphere: stratified shells x a Fibonacci sphere of
    directions; a shaped granule: points through its own rounded body, turned
    with it), and each point deposits V_p/M in the cell that holds it.
    Points of particles touching the wall that fall between the polygonal
    mesh wall and the true cylinder are moved radially onto the polygon's
    inscribed circle, so no solid volume is lost at walls. The deposited
    fields are then smoothed by the screened-Poisson kernel
        (1 - L^2 lap) f_s = f_raw,   L = smoothingWidth x Sauter-mean diameter,
    with zero-flux walls, which keeps the total exactly (the Laplacian's
    face fluxes cancel); then each axial cell layer is scaled back to the
    solid (surface, surface over sphericity) its deposit put there, so that
    no solid crosses the bed top or the grid and the bed's drop does not
    hang on L. The report gives the solid volume before and after.

    Drag. At each write the exchange force per cell volume,
    f = rho Kd (U - Up) (packedBedFoam's registered Kd), goes back to the
    particles through the transpose of the mapping: g = f/(1 - alpha) is the
    force per unit solid volume, scaled by the layer factors and smoothed by
    the same (self-adjoint) kernel, and each sub-particle sample takes g at its cell times its volume. The
    sum over all particles then equals the gas-side exchange force exactly
    (up to the alphaMin floor and the linear-solver tolerance), and is
    reported beside it, and the forces go to `forcesFile` (HDF5,
    /particles/drag_force) and, with the bed, to `dragVtpFile` (VTK PolyData
    for ParaView: point arrays radius, diameter, velocity, drag_force in N). (With a rigid bed nothing needs them between
    writes, so the three smoothing solves stay off the iteration loop.)

    Two modes (`mode`):
      oneWay  the bed is rigid (default).
      twoWay  the coupling holds a live DEM (the packer's checkpoint, restored
              with its contacts and springs) and every `couplingInterval` solver
              iterations (or time steps) hands it the current drag on every
              particle (from iteration `couplingStart` on, once the flow has
              developed), advances it by `demTimePerExchange` seconds under drag
              and gravity, and maps the moved bed again. A soft bed compacts
              under suction until the bed stops moving (largest displacement,
              or the bed height's and the volume-weighted one, per exchange below
              `settledDisplacement` mean diameters), after
              which it is left alone and the flow converges on the final bed.
              On a parallel run every processor advances the same DEM (the
              drag is summed over processors first), so the beds stay
              identical. At writes the moved bed goes to `bedOutFile`.

    Relative file names are relative to the case folder (also in a parallel
    run); "<constant>/bed.h5" names the bed copied into the case.

    Post-processing (packedBedFoam -postProcess): a one-way coupling maps the
    bed as in the run. A two-way one does not restart the DEM: the moved bed's
    fields, written by the run at that time, are used as they are, and its
    output files stay as the run wrote them.

    A missing bed field, Kd or gasProperties stops with a FatalError.

    Its pieces: couplingOptions (the entries below, read and checked),
    bedMapping (the bed onto the mesh, and the drag back to the particles)
    and twoWayBed (the live DEM of mode twoWay).

Usage (system/controlDict functions)
    coupling
    {
        type                sinterbedCoupling;
        libs                ("libsinterbedFoam.so");
        bedFile             "<constant>/bed.h5";
        samplesPerParticle  64;      // 8 .. 4096
        smoothingWidth      1;       // in Sauter-mean particle diameters, >= 0
        sphericity          1;       // (0, 1]; a shaped bed brings its own (only 1 allowed)
        alphaMin            0.1;     // floor of the fluid fraction
        forcesFile          "particleForces.h5";
        dragVtpFile         "postProcessing/coupling/particleDrag.vtp";  // default: postProcessing/<name>/
        writeControl        writeTime;

        mode                twoWay;  // oneWay (default) | twoWay; for twoWay:
        checkpointFile      "<constant>/checkpoint.h5";  // the packer's (default: beside bedFile)
        couplingStart       50;      // solver iterations before the first exchange (let the
                                     // flow develop: early iterations' drag is far off)
        couplingInterval    10;      // solver iterations between exchanges, >= 1
        demTimePerExchange  0.01;    // s of DEM time per exchange, > 0
        settledDisplacement 0.001;   // mean diameters; 0 = never stop moving
        maxExchanges        200;     // then the bed is left as it is
        demThreads          0;       // 0 = OMP_NUM_THREADS or all cores
        bedOutFile          "bedCoupled.h5";
    }

\*---------------------------------------------------------------------------*/
#ifndef functionObjects_sinterbedCoupling_H
#define functionObjects_sinterbedCoupling_H

#include "fvMeshFunctionObject.H"
#include "volFields.H"
#include "bedMapping.H"
#include "couplingOptions.H"
#include "twoWayBed.H"
#include "sinterbed/cfd/particle_bed.hpp"

#include <array>
#include <memory>
#include <vector>

namespace Foam
{
namespace functionObjects
{

class sinterbedCoupling
:
    public fvMeshFunctionObject
{
    sinterbed::couplingOptions options_;
    sinterbed::bedMapping mapping_;
    // The live DEM: made by the first read in mode twoWay and kept by later reads.
    std::unique_ptr<sinterbed::twoWayBed> twoWay_;
    // -postProcess of a two-way run: the written (moved) bed fields are used as they are
    bool postProcessMoved_ = false;

    ::sinterbed::coupling::ParticleBed bed_;
    scalar initialBedHeight_ = 0, initialPorosity_ = 0;
    std::vector<std::array<double, 3>> force_;
    vector totalDrag_ = Zero;

    void requireBedFields(const dictionary& dict) const;
    bool useWrittenBed(const dictionary& dict);
    void loadBed(const dictionary& dict);
    void mapBed();
    void reportMapping() const;
    void exchange();
    void computeForces();
    void writeParticleFiles();
    void writeCouplingJson() const;

public:
    TypeName("sinterbedCoupling");

    sinterbedCoupling(const word& name, const Time& runTime, const dictionary& dict);

    bool read(const dictionary& dict) override;
    bool execute() override;
    bool write() override;
};

} // namespace functionObjects
} // namespace Foam

#endif
