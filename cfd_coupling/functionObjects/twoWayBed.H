/*---------------------------------------------------------------------------*\
Class
    Foam::sinterbed::twoWayBed

Description
    The live DEM bed of a two-way coupling (mode twoWay): the packer's
    checkpoint restored with its contacts and springs, the schedule of its
    exchanges with the flow, and the rule that stops them.

    From solver iteration couplingStart on (early iterations' drag is far
    off), every couplingInterval iterations the bed takes the current drag on
    every particle, advances demTimePerExchange seconds under drag and
    gravity, and is mapped again. It is at rest once an exchange moves no
    particle, or neither the bed's height nor its skeleton (the
    volume-weighted displacement), more than settledDisplacement mean
    diameters: a soft bed's loose fines, shaken or carried by the flow, go on
    moving through its pores long after the skeleton has stopped. After rest,
    or maxExchanges, the bed is left as it is and the flow converges on it.

    On a parallel run every processor advances the same DEM with the drag
    summed over processors, so the beds stay identical. While the bed moves
    the registered flag bedMoving is 1, and the solver does not stop on a
    converged pressure drop.

\*---------------------------------------------------------------------------*/
#ifndef sinterbed_twoWayBed_H
#define sinterbed_twoWayBed_H

#include "fvMesh.H"
#include "couplingOptions.H"
#include "sinterbed/cfd/live_bed.hpp"

#include <array>
#include <memory>
#include <vector>

namespace Foam
{
namespace sinterbed
{

class twoWayBed
{
    const fvMesh& mesh_;
    std::unique_ptr<::sinterbed::coupling::LiveBed> live_;
    label iterations_ = 0;
    label iterationsSinceExchange_ = 0;
    label exchanges_ = 0;
    bool settled_ = false;  // no more exchanges: at rest, or maxExchanges reached
    bool atRest_ = false;
    scalar lastMaxDisplacement_ = 0;
    scalar demSeconds_ = 0;  // wall-clock seconds spent in the DEM

public:
    static const word movingName;

    explicit twoWayBed(const fvMesh& mesh) : mesh_(mesh) {}

    //- The DEM restored from the options' bed and checkpoint files (again
    //  where it was running: the exchange count goes on); returns its bed.
    ::sinterbed::coupling::ParticleBed restart(const couplingOptions& o);

    //- Registers bedMoving = 1 unless the flag is there already.
    void registerMovingFlag() const;

    //- Counts one solver iteration; true where an exchange is due now.
    bool due(const couplingOptions& o);

    //- Advances the DEM under this processor's share of the particles' drag.
    ::sinterbed::coupling::AdvanceReport advance
    (
        const std::vector<std::array<double, 3>>& force, const couplingOptions& o
    );

    ::sinterbed::coupling::ParticleBed snapshot() const { return live_->snapshot(); }

    //- After an exchange and the remap: whether the bed has come to rest
    //  (heightChange over the exchange, dMean the bed's Sauter diameter);
    //  clears bedMoving once no more exchanges follow.
    void judge
    (
        const ::sinterbed::coupling::AdvanceReport& rep, scalar heightChange, scalar dMean,
        const couplingOptions& o
    );

    label exchanges() const { return exchanges_; }
    bool settled() const { return settled_; }
    bool atRest() const { return atRest_; }
    scalar lastMaxDisplacement() const { return lastMaxDisplacement_; }
    scalar demSeconds() const { return demSeconds_; }
    //- DEM time (0 before the DEM is restored)
    scalar time() const { return live_ ? live_->time() : 0.0; }

    //- The moved bed as a bed file (nothing before the DEM is restored).
    void writeBed(const fileName& file) const;
};

} // namespace sinterbed
} // namespace Foam

#endif
