// The pot-grate OpenFOAM case: a cylindrical pot (optional plenum under the
// grid, the bed, a freeboard above it) meshed as an O-grid with blockMesh,
// with the dictionaries packedBedFoam and the potGrateReport function object
// read. All lengths SI (m); mm and mm H2O are converted at the CLI edge.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

namespace sinterbed::foamcase {

enum class Drive { Velocity, Suction };

// The pot-grate test whose permeability the program predicts: a 535 mm bed sucked at 1000 mm
// H2O. A shorter column stands for the pot at the pot's pressure gradient.
namespace potGrateTest {
inline constexpr double bedHeight = 0.535;         // m
inline constexpr double suction = 1000 * 9.80665;  // Pa
// The suction that gives a bed of `height` the pot's gradient.
inline constexpr double suctionOver(double height) { return suction * height / bedHeight; }
}  // namespace potGrateTest

// The fields of a case, in SI. Their recipe keys, units, ranges, defaults and meanings are
// declared once, in case_fields.cpp (docs/user-guide/recipe-reference.md is generated from
// them); each constructor sets its table's defaults.
struct PotGeometry {
    PotGeometry();
    double diameter;   // inner diameter of the pot
    double bedHeight;  // grid to bed top
    double freeboard;  // free gas above the bed (0: none)
    double plenum;     // optional empty windbox under the grid (0: none)
};

struct MeshSpec {
    MeshSpec();
    double cellSize;       // target cell edge in the cross-section
    double axialCellSize;  // 0: same as cellSize
    double innerSquare;    // O-grid inner square half-width / radius
    double wallGrading;    // wall cell / innermost cell of the outer ring, radially
};

struct FlowSpec {
    FlowSpec();
    Drive drive;
    double superficialVelocity;  // m/s, Velocity drive (into the top, downwards)
    double suction;              // Pa below ambient at the outlet, Suction drive
    double temperature;          // K
    double ambientPressure;      // Pa
    std::string density;         // meanBedPressure | constant
    double rho;                  // kg/m3, with density constant
    double effectiveViscosityFactor;
    // The gas-solid drag law (bedProperties dragModel; docs/theory/drag-closures.md).
    std::string drag;
    // Ergun's constants (drag Ergun only): a preset, or both A and B; neither: the ergun preset.
    std::string ergunPreset;
    std::optional<double> ergunA, ergunB;
};

struct BedSpec {
    BedSpec();
    std::string source;  // prescribed | fields | registry
    double porosity;
    double particleDiameter;
    double sphericity;
    std::string radialProfile;  // none | exponential
    double wallPorosity;
    double decayLength;
    std::string endCells;   // layered | cellMean
    std::string switching;  // Gidaspow switch at alpha = 0.8
    // source registry: the DEM bed the sinterbedCoupling function object maps.
    // The case gets copies (constant/bed.h5, constant/checkpoint.h5) that its
    // dictionaries name relatively: it can be moved without its source files.
    std::string bedFile;    // HDF5 bed (recipe: relative to the recipe's folder)
    double smoothingWidth;  // kernel width in mean particle diameters
    int samplesPerParticle;
    // Two-way coupling (registry source): the DEM advances under the drag (sinterbedCoupling mode twoWay).
    std::string coupling;        // one-way | two-way
    std::string checkpointFile;  // the packer's checkpoint (empty: beside bedFile)
    int couplingStart;           // solver iterations before the first exchange
    int couplingInterval;        // solver iterations between exchanges
    double demTimePerExchange;   // s of DEM time per exchange
    double settledDisplacement;  // mean diameters per exchange: below it the bed is settled
    int maxExchanges;
};

struct SolverSpec {
    SolverSpec();
    bool steady;
    int maxIterations;  // steady: pseudo-time steps
    double pressureDropTolerance;
    int pressureDropWindow;
    double residualTolerance;
    int writeInterval;
    double transientEndTime;  // s, transient only
    double transientDeltaT;   // s, transient only
    int np;                   // decomposeParDict subdomains
};

struct CaseSpec {
    PotGeometry pot;
    MeshSpec mesh;
    FlowSpec flow;
    BedSpec bed;
    SolverSpec solver;
    // Folder holding bin/packedBedFoam and lib/libsinterbedFoam.so. Allrun finds
    // them on PATH and LD_LIBRARY_PATH; this one is named only in its hint for
    // a solver it cannot find.
    std::filesystem::path buildDir;
};

// The limits of validate()'s rules between fields, and why (the range of each field alone is
// in case_fields.cpp, beside its declaration).
namespace limits {
// packedBedFoam needs about 1 kB of memory per cell: 2e7 cells fill most of a 24 GiB
// machine (and take a day per thousand iterations on one core).
inline constexpr double maxCells = 2e7;
// The gas has one density (at the mean bed pressure): a suction beyond half the ambient
// pressure changes the density through the bed by more than a factor of two.
inline constexpr double maxSuctionFraction = 0.5;
inline constexpr double maxTransientSteps = 1e7;
}  // namespace limits

// The number of cells the case's blockMeshDict makes, from the geometry and the
// cell sizes (no mesh is built). Finite inputs only; it can be astronomically large.
double meshCellCount(const PotGeometry& pot, const MeshSpec& mesh);

// Throws config::ConfigError (a std::invalid_argument) naming the field, its value in the
// recipe's unit and what is allowed: each field's range (the tables' check()) and the rules
// between fields. `source`: the recipe the spec was read from, for the messages.
void validate(const CaseSpec& spec, const std::string& source = "");

// Writes a complete case into `dir`: a new or empty folder, or the folder of an
// earlier sinterbed case, whose run's results (time folders but 0, processor*,
// postProcessing, log.*, the mesh) are removed first, so that the new case never
// restarts from the old run's latest time. A non-empty folder that is not a
// sinterbed case is refused (std::invalid_argument naming it), nothing touched.
// The DEM bed (registry source) is copied into constant/.
void writePotGrateCase(const CaseSpec& spec, const std::filesystem::path& dir);

// Loads a case recipe (TOML) over the defaults; its keys: docs/user-guide/recipe-reference.md.
CaseSpec loadCaseRecipe(const std::filesystem::path& file);

}  // namespace sinterbed::foamcase
