#include "twoWayBed.H"
#include "uniformDimensionedFields.H"
#include "sinterbed/cfd/particle_bed.hpp"

const Foam::word Foam::sinterbed::twoWayBed::movingName("bedMoving");

::sinterbed::coupling::ParticleBed Foam::sinterbed::twoWayBed::restart(const couplingOptions& o)
{
    live_.reset(new ::sinterbed::coupling::LiveBed(o.bedFile, o.checkpointFile, o.demThreads));
    return live_->snapshot();  // same rows as the file, plus the DEM's own bed report
}

void Foam::sinterbed::twoWayBed::registerMovingFlag() const
{
    if (mesh_.foundObject<uniformDimensionedScalarField>(movingName)) return;
    auto* flag = new uniformDimensionedScalarField
    (
        IOobject(movingName, mesh_.time().timeName(), mesh_, IOobject::NO_READ, IOobject::NO_WRITE),
        dimensionedScalar(movingName, dimless, 1)
    );
    flag->store();
}

bool Foam::sinterbed::twoWayBed::due(const couplingOptions& o)
{
    if (settled_) return false;
    if (++iterations_ < o.couplingStart) return false;
    if (++iterationsSinceExchange_ < o.couplingInterval) return false;
    iterationsSinceExchange_ = 0;
    return true;
}

::sinterbed::coupling::AdvanceReport Foam::sinterbed::twoWayBed::advance
(
    const std::vector<std::array<double, 3>>& force, const couplingOptions& o
)
{
    // Every processor advances the same DEM with the drag summed over processors.
    List<vector> all(force.size(), Zero);
    forAll(all, i) all[i] = vector(force[i][0], force[i][1], force[i][2]);
    Pstream::listCombineGather(all, plusEqOp<vector>());
    Pstream::listCombineScatter(all);
    std::vector<std::array<double, 3>> F(all.size());
    forAll(all, i) F[i] = {all[i].x(), all[i].y(), all[i].z()};

    ::sinterbed::coupling::AdvanceReport rep;
    try
    {
        live_->setExternalForces(F);
        rep = live_->advance(o.demTimePerExchange);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << "two-way DEM step: " << e.what() << exit(FatalError);
    }
    ++exchanges_;
    demSeconds_ += rep.wallSeconds;
    lastMaxDisplacement_ = rep.maxDisplacement;
    return rep;
}

void Foam::sinterbed::twoWayBed::judge
(
    const ::sinterbed::coupling::AdvanceReport& rep, scalar heightChange, scalar dMean,
    const couplingOptions& o
)
{
    const scalar threshold = o.settledDisplacement*dMean;
    atRest_ = o.settledDisplacement > 0
           && (rep.maxDisplacement < threshold
            || (mag(heightChange) < threshold && rep.skeletonDisplacement < threshold));
    settled_ = atRest_ || exchanges_ >= o.maxExchanges;
    if (settled_)
    {
        mesh_.lookupObjectRef<uniformDimensionedScalarField>(movingName).value() = 0;
    }
}

void Foam::sinterbed::twoWayBed::writeBed(const fileName& file) const
{
    if (!live_) return;  // post-processing: the run's file stays
    try
    {
        live_->writeBed(file);
    }
    catch (const std::exception& e)
    {
        FatalErrorInFunction << "writing " << file << ": " << e.what() << exit(FatalError);
    }
}
