/*---------------------------------------------------------------------------*\
Struct
    Foam::sinterbed::couplingOptions

Description
    The entries of a sinterbedCoupling function object (their meaning and
    defaults: sinterbedCoupling.H), read and checked in one place, so that a
    bad entry stops the run before any bed file is opened. The two-way
    entries are read and checked in either mode: a typo in a one-way case's
    two-way entries would otherwise surface only when the mode is switched.

\*---------------------------------------------------------------------------*/
#ifndef sinterbed_couplingOptions_H
#define sinterbed_couplingOptions_H

#include "dictionary.H"
#include "fileName.H"
#include "Time.H"
#include "bedMapping.H"

namespace Foam
{
namespace sinterbed
{

struct couplingOptions
{
    // Files, absolute: relative names are taken relative to the case folder
    fileName bedFile;
    fileName forcesFile;
    fileName dragVtpFile;

    bedMapping::settings mapping;

    // The coupling mode and the two-way entries
    bool twoWay = false;
    fileName checkpointFile;
    fileName bedOutFile;
    label couplingStart = 50;
    label couplingInterval = 10;
    label maxExchanges = 200;
    label demThreads = 0;
    scalar demTimePerExchange = 0.01;
    scalar settledDisplacement = 0.001;
};

//- Every entry of a coupling dictionary, checked; FatalIOError naming the
//  entry, its value and what is allowed. `name` is the function object's:
//  the default dragVtpFile lies in postProcessing/<name>/.
couplingOptions readCouplingOptions
(
    const dictionary& dict, const Time& time, const word& name
);

} // namespace sinterbed
} // namespace Foam

#endif
