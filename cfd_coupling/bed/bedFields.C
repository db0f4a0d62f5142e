#include "bedFields.H"
#include "zeroGradientFvPatchFields.H"
#include "uniformDimensionedFields.H"
#include "functionObject.H"

#include <sstream>
#include <vector>

const Foam::word Foam::sinterbed::bedFields::alphaName("alpha.air");
const Foam::word Foam::sinterbed::bedFields::dpName("dp");
const Foam::word Foam::sinterbed::bedFields::sphericityName("sphericity");
const Foam::word Foam::sinterbed::bedFields::UpName("U.particles");
const Foam::word Foam::sinterbed::bedFields::bedFractionName("bedFraction");
const Foam::word Foam::sinterbed::bedFields::bedMappedName("bedMapped");

namespace
{

// An interval as a user reads it: "(0, 1]", "[0, 1]", "(0, inf)".
std::string intervalText(Foam::scalar lo, bool loOpen, Foam::scalar hi)
{
    std::ostringstream os;
    os << (loOpen ? "(" : "[") << lo << ", ";
    if (hi == Foam::GREAT) os << "inf)";
    else os << hi << "]";
    return os.str();
}

} // namespace

Foam::scalar Foam::sinterbed::bedFields::rangeEntry
(
    const dictionary& dict, const word& key, scalar lo, bool loOpen, scalar hi
) const
{
    const scalar value = dict.get<scalar>(key);
    const bool ok = (loOpen ? value > lo : value >= lo) && value <= hi;
    if (!ok)
    {
        FatalIOErrorInFunction(dict)
            << "Entry " << key << " = " << value << " is not allowed: it must lie in "
            << intervalText(lo, loOpen, hi).c_str() << exit(FatalIOError);
    }
    return value;
}

Foam::sinterbed::bedFields::bedFields(const fvMesh& mesh)
:
    IOdictionary
    (
        IOobject
        (
            "bedProperties",
            mesh.time().constant(),
            mesh,
            IOobject::MUST_READ_IF_MODIFIED,
            IOobject::NO_WRITE
        )
    ),
    mesh_(mesh),
    source_(source::prescribed),
    bedBottom_(get<scalar>("bedBottom")),
    bedTop_(get<scalar>("bedTop")),
    layeredEndCells_(true),
    drag_(dragModel::New(*this))
{
    if (!(bedTop_ > bedBottom_))
    {
        FatalIOErrorInFunction(*this)
            << "bedTop = " << bedTop_ << " must be above bedBottom = " << bedBottom_
            << exit(FatalIOError);
    }
    const word endCells(getOrDefault<word>("endCells", "layered"));
    if (endCells == "cellMean") layeredEndCells_ = false;
    else if (endCells != "layered")
    {
        FatalIOErrorInFunction(*this)
            << "endCells " << endCells << " is not allowed; valid values: layered, cellMean"
            << exit(FatalIOError);
    }

    const word src(get<word>("source"));
    for (const sourceEntry& entry : sources_)
    {
        if (src != entry.name) continue;
        source_ = entry.kind;
        (this->*entry.build)();
        return;
    }
    std::string valid;
    for (const sourceEntry& entry : sources_)
    {
        valid += (valid.empty() ? "" : ", ") + std::string(entry.name);
    }
    FatalIOErrorInFunction(*this)
        << "source " << src << " is not allowed; valid values: " << valid.c_str() << exit(FatalIOError);
}

namespace
{
template<class Type>
const Type& lookupBedField(const Foam::fvMesh& mesh, const Foam::word& name)
{
    if (!mesh.foundObject<Type>(name))
    {
        FatalErrorInFunction
            << "Field " << name << " is not in the object registry. With source "
            << "registry a coupling function object (sinterbedCoupling) must register "
            << "it; with source fields it must be in the 0/ folder."
            << Foam::exit(Foam::FatalError);
    }
    return mesh.lookupObject<Type>(name);
}
}

const Foam::volScalarField& Foam::sinterbed::bedFields::alpha() const
{ return lookupBedField<volScalarField>(mesh_, alphaName); }
const Foam::volScalarField& Foam::sinterbed::bedFields::dp() const
{ return lookupBedField<volScalarField>(mesh_, dpName); }
const Foam::volScalarField& Foam::sinterbed::bedFields::sphericity() const
{ return lookupBedField<volScalarField>(mesh_, sphericityName); }
const Foam::volVectorField& Foam::sinterbed::bedFields::Up() const
{ return lookupBedField<volVectorField>(mesh_, UpName); }

const Foam::volScalarField* Foam::sinterbed::bedFields::bedFraction() const
{
    return mesh_.findObject<volScalarField>(bedFractionName);
}

void Foam::sinterbed::bedFields::requireMapped() const
{
    if (source_ == source::registry
     && mesh_.lookupObject<uniformDimensionedScalarField>(bedMappedName).value() <= 0)
    {
        FatalErrorInFunction
            << "bedProperties has source registry, but no coupling function object has "
            << "mapped a bed into " << alphaName << ": sinterbedCoupling is missing from "
            << "controlDict's functions, or it failed to load (see the warning above)"
            << (functionObject::postProcess
                ? "; post-processing, time " + mesh_.time().timeName() + " holds no written bed "
                  "fields either (" + alphaName + ", " + dpName + ", " + sphericityName + ", " + UpName + ")"
                : std::string()).c_str()
            << exit(FatalError);
    }
}

void Foam::sinterbed::bedFields::validate() const
{
    struct check { const volScalarField& f; scalar lo; bool loOpen; scalar hi; };
    const volScalarField* frac = bedFraction();
    std::vector<check> checks{{alpha(), 0, true, 1}, {dp(), 0, true, GREAT}, {sphericity(), 0, true, 1}};
    if (frac) checks.push_back({*frac, 0, false, 1});
    for (const check& c : checks)
    {
        label bad = -1;
        forAll(c.f, celli)
        {
            const scalar v = c.f[celli];
            if (!((c.loOpen ? v > c.lo : v >= c.lo) && v <= c.hi) || std::isnan(v)) { bad = celli; break; }
        }
        if (returnReduce(bad >= 0, orOp<bool>()))
        {
            if (bad >= 0)
            {
                Perr<< "Field " << c.f.name() << " = " << c.f[bad] << " in cell " << bad
                    << " at " << mesh_.C()[bad] << endl;
            }
            FatalErrorInFunction
                << "Field " << c.f.name() << " has a value outside the allowed range "
                << intervalText(c.lo, c.loOpen, c.hi).c_str()
                << " (min " << gMin(c.f) << ", max " << gMax(c.f) << ")"
                << exit(FatalError);
        }
    }
}

Foam::scalar Foam::sinterbed::bedFields::parallelResistance
(
    const scalarList& groups, scalar us, scalar d, scalar phi, scalar rho, scalar mu
) const
{
    // Sub-cell streams side by side under one pressure gradient G: find G with
    // mean_q us_q(G) = us. Each stream's resistance is G_q(u) = (c0 + c1 u) u,
    // c0 the Stokes limit and c1 the slope at the cell's velocity (exact for
    // the Ergun branch, a local linearisation elsewhere).
    const label n = groups.size();
    scalarList c0(n), c1(n);
    scalar Gguess = 0;
    forAll(groups, q)
    {
        const scalar e = groups[q];
        c0[q] = drag_->beta(e, 0, d, phi, rho, mu)/sqr(e);
        c1[q] = max((drag_->beta(e, us/e, d, phi, rho, mu)/sqr(e) - c0[q])/us, 0.0);
        Gguess += (c0[q] + c1[q]*us)*us/n;
    }
    auto uOf = [&](label q, scalar G)
    {
        return c1[q] > VSMALL*c0[q]
            ? 2*G/(c0[q] + Foam::sqrt(sqr(c0[q]) + 4*c1[q]*G))
            : G/c0[q];
    };
    scalar G = Gguess;
    for (int pass = 0; pass < 4; ++pass)
    {
        for (int it = 0; it < 50; ++it)
        {
            scalar sum = 0, dsum = 0;
            forAll(groups, q)
            {
                sum += uOf(q, G)/n;
                dsum += 1/(Foam::sqrt(sqr(c0[q]) + 4*c1[q]*G)*n);
            }
            const scalar step = (sum - us)/dsum;
            G = max(G - step, 0.5*G);
            if (mag(step) < 1e-12*G) break;
        }
        // Re-linearise each stream at its own velocity (outside the Ergun
        // branch the inertial term is not exactly linear in u).
        forAll(groups, q)
        {
            const scalar e = groups[q], u = max(uOf(q, G), 1e-12);
            c1[q] = max((drag_->beta(e, u/e, d, phi, rho, mu)/sqr(e) - c0[q])/u, 0.0);
        }
    }
    return G;
}

Foam::tmp<Foam::volScalarField> Foam::sinterbed::bedFields::Kd
(
    const volVectorField& Us, scalar rho, scalar mu
) const
{
    const volScalarField& alphaF = alpha();
    const scalarField& d = dp();
    const scalarField& phi = sphericity();
    const vectorField& Up = this->Up();
    const volScalarField* frac = layeredEndCells_ ? bedFraction() : nullptr;

    tmp<volScalarField> tKd
    (
        new volScalarField
        (
            IOobject("Kd", mesh_.time().timeName(), mesh_),
            mesh_,
            dimensionedScalar("zero", dimless/dimTime, 0),
            zeroGradientFvPatchScalarField::typeName
        )
    );
    scalarField& Kd = tKd.ref().primitiveFieldRef();
    forAll(Kd, celli)
    {
        const scalar a = alphaF[celli];
        const scalar f = frac ? (*frac)[celli] : 1.0;
        if (f <= 0 || a >= 1) continue;
        // Porosity of the bed layer of the cell (the whole cell where f = 1).
        const scalar aBed = max(1 - (1 - a)/f, SMALL);
        const scalar us = max(mag(Us[celli]), 1e-12);
        // Resistance of the bed layer, -dp/dz at superficial velocity us.
        scalar G;
        const bool parallel = celli < subPorosity_.size() && !subPorosity_[celli].empty();
        if (!parallel)
        {
            const scalar slip = mag(Us[celli]/aBed - Up[celli]);
            G = drag_->beta(aBed, slip, d[celli], phi[celli], rho, mu)*us/sqr(aBed);
        }
        else
        {
            G = parallelResistance(subPorosity_[celli], us, d[celli], phi[celli], rho, mu);
        }
        // Series sum over the layers: -dp/dz = f G = rho Kd U, with U = Us/a.
        Kd[celli] = a*f*G/(rho*us);
    }
    tKd.ref().correctBoundaryConditions();
    return tKd;
}
