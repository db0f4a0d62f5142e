/*---------------------------------------------------------------------------*\
Class
    Foam::sinterbed::bedFields

Description
    The granular-bed fields the pot-grate solver needs, read from
    constant/bedProperties. The solver looks every field up by name in the
    mesh's object registry, wherever it came from:

        alpha.air     fluid volume fraction (porosity) of the cell, (0, 1]
        dp            local Sauter-mean particle diameter [m], > 0
        sphericity    particle sphericity, (0, 1]
        U.particles   particle velocity [m/s]
        bedFraction   fraction of the cell's height inside the bed, [0, 1]
                      (optional; 1 where absent)

    `source` selects who puts them there:
        prescribed  this class computes them from the `prescribed` dictionary:
                    a uniform bed, optionally with an exponential radial
                    porosity profile (looser near the wall), between
                    bedBottom and bedTop;
        fields      this class reads them from the case's 0/ folder;
        registry    this class registers gas-only fields (alpha.air = 1) and a
                    coupling function object (sinterbedCoupling) fills them when
                    it is constructed, before the first iteration.

    End cells. A cell cut by a bed end holds a layer of bed and a layer of
    free gas in series. Averaging the porosity over the cell and evaluating
    the drag there under-predicts the resistance, because beta/alpha^2 is
    strongly convex in alpha (a cell half in a 0.4 bed reads 0.7 and gets a
    tenth of the half-bed's resistance). With `endCells layered` the drag of
    such a cell is the series sum of its layers: the bed layer's porosity
    alpha_b = 1 - (1 - alpha)/bedFraction carries the drag, the gas layer
    none. `endCells cellMean` keeps the naive cell-mean evaluation (for
    comparison only). The pot-grate case generator also puts mesh faces at
    both bed ends, so that no cell is cut at all.

    Cells across a radial profile. Where the prescribed porosity varies
    inside a cell across the (axial) flow, the cell's streams run side by
    side: their flows add at one pressure gradient. The cell keeps its
    sub-cell porosity distribution (32 equal-weight groups of a degree-2
    quadrature) and its drag is that of the parallel streams, so a wall
    channel narrower than a cell is not averaged away.

\*---------------------------------------------------------------------------*/
#ifndef sinterbed_bedFields_H
#define sinterbed_bedFields_H

#include "IOdictionary.H"
#include "volFields.H"
#include "dragModel.H"

namespace Foam
{
namespace sinterbed
{

class bedFields
:
    public IOdictionary
{
public:
    enum class source { prescribed, fields, registry };

private:
    const fvMesh& mesh_;
    source source_;
    scalar bedBottom_;
    scalar bedTop_;
    bool layeredEndCells_;
    autoPtr<dragModel> drag_;

    // Fields owned here for the prescribed and fields sources.
    autoPtr<volScalarField> alphaPtr_;
    autoPtr<volScalarField> dpPtr_;
    autoPtr<volScalarField> sphericityPtr_;
    autoPtr<volVectorField> UpPtr_;
    autoPtr<volScalarField> bedFractionPtr_;

    // Sub-cell porosity distribution (equal-weight groups) of the prescribed
    // bed where the profile varies across a cell; empty where it does not.
    static constexpr int nSubGroups = 32;
    List<scalarList> subPorosity_;

    scalar parallelResistance
    (
        const scalarList& groups, scalar us, scalar d, scalar phi, scalar rho, scalar mu
    ) const;

    // The sources, each filling the fields its own way: the selection table
    // of `source` (its order is the one an error lists them in).
    struct sourceEntry
    {
        const char* name;
        source kind;
        void (bedFields::*build)();
    };
    static const sourceEntry sources_[3];

    // The `prescribed` sub-dictionary's bed.
    struct prescribedBed
    {
        scalar porosity = 0, diameter = 0, sphericity = 0;
        word profile;                               // none | exponential
        scalar wallPorosity = 0, decayLength = 1;   // of the exponential profile
    };

    void buildPrescribed();
    prescribedBed readPrescribed() const;
    void fillPrescribed(const prescribedBed& bed);
    void readFromCase();
    void createForRegistry();
    IOobject fieldIO(const word& name, bool read) const;
    scalar rangeEntry(const dictionary& dict, const word& key, scalar lo, bool loOpen, scalar hi) const;

public:
    static const word alphaName;
    static const word dpName;
    static const word sphericityName;
    static const word UpName;
    static const word bedFractionName;
    //- Registered with source registry: 0 until a coupling has mapped a bed (then 1)
    static const word bedMappedName;

    explicit bedFields(const fvMesh& mesh);

    scalar bedBottom() const { return bedBottom_; }
    scalar bedTop() const { return bedTop_; }
    scalar bedHeight() const { return bedTop_ - bedBottom_; }
    bool layeredEndCells() const { return layeredEndCells_; }
    const dragModel& drag() const { return drag_(); }

    const volScalarField& alpha() const;
    const volScalarField& dp() const;
    const volScalarField& sphericity() const;
    const volVectorField& Up() const;
    //- Null pointer where no bedFraction field is registered (treated as 1).
    const volScalarField* bedFraction() const;

    //- Check the registered fields' values; FatalError naming field, cell and range.
    void validate() const;
    //- With source registry: stop unless a coupling function object has mapped
    //  a bed (call once the function objects are loaded, in the time loop)
    void requireMapped() const;

    //- Exchange coefficient over gas density, Kd = beta_B/rho [1/s], for the
    //  momentum form used by packedBedFoam (-grad p, drag beta/alpha), from
    //  the cell superficial velocity Us = alpha U.
    tmp<volScalarField> Kd(const volVectorField& Us, scalar rho, scalar mu) const;
};

} // namespace sinterbed
} // namespace Foam

#endif
