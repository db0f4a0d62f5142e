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

struct PotGeometry {
    double diameter = 0.140;     // inner diameter of the pot
    double bedHeight = potGrateTest::bedHeight;  // grid to bed top
    double freeboard = 0.030;    // free gas above the bed
    double plenum = 0.0;         // optional empty windbox under the grid (0: none)
};

struct MeshSpec {
    double cellSize = 0.005;       // target cell edge in the cross-section
    double axialCellSize = 0.0;    // 0: same as cellSize
    double innerSquare = 0.45;     // O-grid inner square half-width / radius
    double wallGrading = 1.0;      // wall cell / innermost cell of the outer ring, radially
};

struct FlowSpec {
    Drive drive = Drive::Velocity;
    double superficialVelocity = 0.68;   // m/s, Velocity drive (into the top, downwards)
    double suction = potGrateTest::suction;  // Pa below ambient at the outlet, Suction drive
    double temperature = 293.15;         // K
    double ambientPressure = 101325.0;   // Pa
    std::string density = "meanBedPressure";  // meanBedPressure | constant
    double rho = 1.2;                    // with density constant
    double effectiveViscosityFactor = 1.0;
    // The gas-solid drag law (bedProperties dragModel; docs/theory/drag-closures.md):
    // Gidaspow | Ergun | BeetstraVanDerHoefKuipers | EisfeldSchnitzlein.
    std::string drag = "Gidaspow";
    // Ergun's constants (drag Ergun only): a preset, ergun (150, 1.75) | macdonaldSmooth
    // (180, 1.8) | macdonaldRough (180, 4.0), or both A and B; neither: the ergun preset.
    std::string ergunPreset;
    std::optional<double> ergunA, ergunB;
};

struct BedSpec {
    std::string source = "prescribed";   // prescribed | fields | registry
    double porosity = 0.40;
    double particleDiameter = 0.003;
    double sphericity = 1.0;
    std::string radialProfile = "none";  // none | exponential
    double wallPorosity = 1.0;
    double decayLength = 0.0015;
    std::string endCells = "layered";    // layered | cellMean
    std::string switching = "sharp";     // Gidaspow switch at alpha = 0.8
    // source registry: the DEM bed the sinterbedCoupling function object maps.
    // The case gets copies (constant/bed.h5, constant/checkpoint.h5) that its
    // dictionaries name relatively: it can be moved without its source files.
    std::string bedFile;                 // HDF5 bed (recipe: relative to the recipe's folder)
    double smoothingWidth = 1.0;         // kernel width in mean particle diameters
    int samplesPerParticle = 64;
    // Two-way coupling (registry source): the DEM advances under the drag (sinterbedCoupling mode twoWay).
    std::string coupling = "one-way";    // one-way | two-way
    std::string checkpointFile;          // the packer's checkpoint (default: beside bedFile)
    int couplingStart = 50;              // solver iterations before the first exchange
    int couplingInterval = 10;           // solver iterations between exchanges
    double demTimePerExchange = 0.01;    // s of DEM time per exchange
    double settledDisplacement = 1e-3;   // mean diameters per exchange: below it the bed is settled
    int maxExchanges = 200;
};

struct SolverSpec {
    bool steady = true;
    int maxIterations = 3000;            // steady: pseudo-time steps
    double pressureDropTolerance = 1e-4;
    int pressureDropWindow = 50;
    double residualTolerance = 1e-5;
    int writeInterval = 500;
    double transientEndTime = 0.5;       // s, transient only
    double transientDeltaT = 1e-3;       // s, transient only
    int np = 1;                          // decomposeParDict subdomains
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

// What validate() allows, and why. Lengths in m, temperatures in K, pressures in Pa.
namespace limits {
// packedBedFoam needs about 1 kB of memory per cell: 2e7 cells fill most of a 24 GiB
// machine (and take a day per thousand iterations on one core).
inline constexpr double maxCells = 2e7;
// A laboratory column to an industrial sinter pot.
inline constexpr double minPotDiameter = 0.010, maxPotDiameter = 5.0;
inline constexpr double minBedHeight = 0.010, maxBedHeight = 5.0;
inline constexpr double maxFreeboard = 5.0, maxPlenum = 5.0;
// Sutherland's law (air_properties.hpp) is within 2 % of air's viscosity from 170 K to 1900 K.
inline constexpr double minTemperature = 170.0, maxTemperature = 1900.0;
// Air as an ideal gas: a tenth of an atmosphere to ten atmospheres.
inline constexpr double minAmbientPressure = 1e4, maxAmbientPressure = 1e6;
// The gas has one density (at the mean bed pressure): a suction beyond half the ambient
// pressure changes the density through the bed by more than a factor of two.
inline constexpr double maxSuctionFraction = 0.5;
// The flow is incompressible: the interstitial velocity stays far below the speed of sound
// (Mach 0.3 is ~100 m/s; a porosity of 0.3 turns 30 m/s superficial into 100 m/s).
inline constexpr double maxSuperficialVelocity = 30.0;
// A freeboard or plenum is 0 (none) or at least 1 mm: a thinner layer makes a block of
// cells far flatter than they are wide, which blockMesh builds but no solver resolves.
inline constexpr double minFreeboard = 1e-3, minPlenum = 1e-3;
inline constexpr double minParticleDiameter = 1e-6;
// A constant gas density: air from a tenth of an atmosphere at 1900 K (0.018 kg/m3) to a
// dense gas; outside it the gas is no gas the drag laws were fitted for.
inline constexpr double minConstantDensity = 0.01, maxConstantDensity = 100.0;
inline constexpr double maxEffectiveViscosityFactor = 100.0;
// The wall profile's e-folding length: a micrometre (the smallest particle) to the pot's radius,
// beyond which the whole bed is "wall".
inline constexpr double minDecayLength = 1e-6;
// The coupling's smoothing kernel, in mean particle diameters: wider than 100 it spreads one
// particle's volume across the widest pot's section.
inline constexpr double maxSmoothingWidth = 100.0;
// Two-way coupling: the DEM time per exchange is a fraction of a pour's settling (seconds), and
// a settled bed moves less than a diameter per exchange.
inline constexpr double maxDemTimePerExchange = 10.0;
inline constexpr double maxSettledDisplacement = 1.0;
// The transient solver: a time step from 1 ns (a thousandth of the 1 us a Courant number of 1
// needs at 100 m/s in 0.1 mm cells) to 1 s, and an hour of flow at most (longer than a whole sinter-pot run).
inline constexpr double minDeltaT = 1e-9, maxDeltaT = 1.0, maxEndTime = 3600.0;
inline constexpr double maxTransientSteps = 1e7;
// Relative convergence tolerances: a change larger than the value itself is no criterion.
inline constexpr double maxTolerance = 1.0;
}  // namespace limits

// The number of cells the case's blockMeshDict makes, from the geometry and the
// cell sizes (no mesh is built). Finite inputs only; it can be astronomically large.
double meshCellCount(const PotGeometry& pot, const MeshSpec& mesh);

// Throws std::invalid_argument naming the field, its value and what is allowed.
void validate(const CaseSpec& spec);

// Writes a complete case into `dir`: a new or empty folder, or the folder of an
// earlier sinterbed case, whose run's results (time folders but 0, processor*,
// postProcessing, log.*, the mesh) are removed first, so that the new case never
// restarts from the old run's latest time. A non-empty folder that is not a
// sinterbed case is refused (std::invalid_argument naming it), nothing touched.
// The DEM bed (registry source) is copied into constant/.
void writePotGrateCase(const CaseSpec& spec, const std::filesystem::path& dir);

// Loads a case recipe (TOML) over the defaults; see openfoam_case/README.md.
CaseSpec loadCaseRecipe(const std::filesystem::path& file);

}  // namespace sinterbed::foamcase
