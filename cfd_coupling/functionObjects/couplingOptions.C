#include "couplingOptions.H"

namespace
{

using namespace Foam;
using Foam::sinterbed::couplingOptions;

// Relative file names are relative to the case folder (the global one in a
// parallel run, not processorN/), so that a case can be moved with its bed;
// "<constant>/bed.h5" works as well.
fileName caseFile(const Time& time, fileName f)
{
    f.expand();
    return f.isAbsolute() ? f : fileName(time.globalPath()/f);
}

void readFiles(couplingOptions& o, const dictionary& dict, const Time& time, const word& name)
{
    o.bedFile = caseFile(time, dict.get<fileName>("bedFile"));
    o.forcesFile = caseFile(time, dict.getOrDefault<fileName>("forcesFile", "particleForces.h5"));
    o.dragVtpFile = caseFile(time, dict.getOrDefault<fileName>
    (
        "dragVtpFile", fileName("postProcessing")/name/"particleDrag.vtp"
    ));
}

void readMappingEntries(Foam::sinterbed::bedMapping::settings& m, const dictionary& dict)
{
    m.samplesPerParticle = dict.getOrDefault<label>("samplesPerParticle", m.samplesPerParticle);
    m.smoothingWidth = dict.getOrDefault<scalar>("smoothingWidth", m.smoothingWidth);
    m.sphericity = dict.getOrDefault<scalar>("sphericity", m.sphericity);
    m.alphaMin = dict.getOrDefault<scalar>("alphaMin", m.alphaMin);
}

void readMode(couplingOptions& o, const dictionary& dict)
{
    const word mode = dict.getOrDefault<word>("mode", "oneWay");
    if (mode != "oneWay" && mode != "twoWay")
    {
        FatalIOErrorInFunction(dict) << "mode = " << mode
            << " is not allowed: it must be oneWay or twoWay" << exit(FatalIOError);
    }
    o.twoWay = mode == "twoWay";
}

void readTwoWayEntries(couplingOptions& o, const dictionary& dict, const Time& time)
{
    o.checkpointFile = caseFile
    (
        time, dict.getOrDefault<fileName>("checkpointFile", o.bedFile.path()/"checkpoint.h5")
    );
    o.bedOutFile = caseFile(time, dict.getOrDefault<fileName>("bedOutFile", "bedCoupled.h5"));
    o.couplingInterval = dict.getOrDefault<label>("couplingInterval", o.couplingInterval);
    o.couplingStart = dict.getOrDefault<label>("couplingStart", o.couplingStart);
    o.demTimePerExchange = dict.getOrDefault<scalar>("demTimePerExchange", o.demTimePerExchange);
    o.settledDisplacement = dict.getOrDefault<scalar>("settledDisplacement", o.settledDisplacement);
    o.maxExchanges = dict.getOrDefault<label>("maxExchanges", o.maxExchanges);
    o.demThreads = dict.getOrDefault<label>("demThreads", o.demThreads);
}

void checkTwoWayEntries(const couplingOptions& o, const dictionary& dict)
{
    if (o.couplingInterval < 1)
    {
        FatalIOErrorInFunction(dict) << "couplingInterval = " << o.couplingInterval
            << " is not allowed: it must be >= 1 (solver iterations)" << exit(FatalIOError);
    }
    if (!(o.demTimePerExchange > 0))
    {
        FatalIOErrorInFunction(dict) << "demTimePerExchange = " << o.demTimePerExchange
            << " is not allowed: it must be > 0 (s)" << exit(FatalIOError);
    }
    if (!(o.settledDisplacement >= 0) || o.maxExchanges < 0 || o.demThreads < 0 || o.couplingStart < 0)
    {
        FatalIOErrorInFunction(dict) << "settledDisplacement (" << o.settledDisplacement
            << "), maxExchanges (" << o.maxExchanges << "), couplingStart (" << o.couplingStart
            << ") and demThreads (" << o.demThreads
            << ") must be >= 0" << exit(FatalIOError);
    }
}

void checkMappingEntries(const Foam::sinterbed::bedMapping::settings& m, const dictionary& dict)
{
    if (m.samplesPerParticle < 8 || m.samplesPerParticle > 4096)
    {
        FatalIOErrorInFunction(dict) << "samplesPerParticle = " << m.samplesPerParticle
            << " is not allowed: it must lie in [8, 4096]" << exit(FatalIOError);
    }
    if (!(m.smoothingWidth >= 0))
    {
        FatalIOErrorInFunction(dict) << "smoothingWidth = " << m.smoothingWidth
            << " is not allowed: it must be >= 0 (particle diameters)" << exit(FatalIOError);
    }
    if (!(m.sphericity > 0 && m.sphericity <= 1))
    {
        FatalIOErrorInFunction(dict) << "sphericity = " << m.sphericity
            << " is not allowed: it must lie in (0, 1]" << exit(FatalIOError);
    }
    if (!(m.alphaMin > 0 && m.alphaMin < 1))
    {
        FatalIOErrorInFunction(dict) << "alphaMin = " << m.alphaMin
            << " is not allowed: it must lie in (0, 1)" << exit(FatalIOError);
    }
}

} // namespace

Foam::sinterbed::couplingOptions Foam::sinterbed::readCouplingOptions
(
    const dictionary& dict, const Time& time, const word& name
)
{
    // Of several bad entries, the one reported is the first in this order.
    couplingOptions o;
    readFiles(o, dict, time, name);
    readMappingEntries(o.mapping, dict);
    readMode(o, dict);
    readTwoWayEntries(o, dict, time);
    checkTwoWayEntries(o, dict);
    checkMappingEntries(o.mapping, dict);
    return o;
}
