// The pot-grate case generator: its validation messages and the geometry of
// the O-grid it writes (checked by parsing the written blockMeshDict).
#include "sinterbed/foamcase/pot_grate_case.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <regex>
#include <sstream>
#include <vector>

namespace fs = std::filesystem;
using namespace sinterbed::foamcase;

namespace {

std::string slurp(const fs::path& p)
{
    std::ifstream in(p);
    std::stringstream ss;
    ss << in.rdbuf();
    return ss.str();
}

fs::path freshDir(const std::string& name)
{
    const fs::path dir = fs::temp_directory_path() / ("sinterbed_case_test_" + name);
    fs::remove_all(dir);
    return dir;
}

void expectRejected(CaseSpec spec, const std::string& needle1, const std::string& needle2)
{
    try {
        validate(spec);
        FAIL() << "accepted; expected an error naming " << needle1;
    } catch (const std::invalid_argument& e) {
        const std::string msg = e.what();
        EXPECT_NE(msg.find(needle1), std::string::npos) << msg;
        EXPECT_NE(msg.find(needle2), std::string::npos) << msg;
    }
}

// A pot of the given diameter, bed height, freeboard and plenum (m).
PotGeometry pot(double diameter, double bedHeight, double freeboard, double plenum)
{
    PotGeometry p;
    p.diameter = diameter;
    p.bedHeight = bedHeight;
    p.freeboard = freeboard;
    p.plenum = plenum;
    return p;
}

// The default O-grid at a cell size (m), the axial size the same.
MeshSpec cells(double cellSize)
{
    MeshSpec m;
    m.cellSize = cellSize;
    m.axialCellSize = 0;
    m.innerSquare = 0.45;
    m.wallGrading = 1;
    return m;
}

struct Vertex { double x, y, z; };

std::vector<Vertex> vertices(const std::string& dict)
{
    const auto start = dict.find("vertices");
    const auto end = dict.find(");", start);
    const std::string block = dict.substr(start, end - start);
    std::vector<Vertex> v;
    const std::regex re(R"(\(([-0-9.e]+) ([-0-9.e]+) ([-0-9.e]+)\))");
    for (auto it = std::sregex_iterator(block.begin(), block.end(), re); it != std::sregex_iterator(); ++it)
        v.push_back({std::stod((*it)[1]), std::stod((*it)[2]), std::stod((*it)[3])});
    return v;
}

}  // namespace

TEST(CaseGenerator, DefaultSpecIsValid) { EXPECT_NO_THROW(validate(CaseSpec{})); }

TEST(CaseGenerator, RejectsBadValuesNamingTheField)
{
    CaseSpec s;
    s.pot.diameter = -0.1;
    expectRejected(s, "pot.diameter_mm = -100:", "[10, 5000] mm");
    s = {};
    s.bed.porosity = 0;
    expectRejected(s, "bed.porosity = 0:", "(0, 1]");
    s = {};
    s.bed.porosity = 1.01;
    expectRejected(s, "bed.porosity = 1.01", "(0, 1]");
    s = {};
    s.bed.particleDiameter = 0.2;
    expectRejected(s, "bed.particle_diameter_mm = 200:", "smaller than the pot diameter (pot.diameter_mm = 140)");
    s = {};
    s.bed.source = "dem";
    expectRejected(s, "bed.source = \"dem\"", "\"prescribed\", \"fields\", \"registry\"");
    s = {};
    s.flow.drive = Drive::Suction;
    s.flow.suction = 2e5;
    expectRejected(s, "flow.suction_mm_h2o = 20394.3:", "below the ambient pressure");
    s = {};
    s.mesh.cellSize = 0.05;
    expectRejected(s, "mesh.cell_size_mm = 50:", "quarter of the pot diameter (pot.diameter_mm = 140)");
    s = {};
    s.solver.np = 0;
    expectRejected(s, "solver.np = 0:", "a whole number, [1, 1024]");
}

TEST(CaseGenerator, OGridHasFacesAtGridAndBedTop)
{
    CaseSpec s;
    s.pot = pot(0.140, 0.535, 0.030, 0.050);
    const fs::path dir = freshDir("ogrid");
    writePotGrateCase(s, dir);
    const std::string dict = slurp(dir / "system/blockMeshDict");
    const auto v = vertices(dict);
    ASSERT_EQ(v.size(), 4u * 8u) << "8 vertices on each of the 4 levels";
    const double levels[4] = {-0.050, 0.0, 0.535, 0.565};
    for (size_t k = 0; k < 4; ++k) {
        for (size_t i = 0; i < 8; ++i) {
            const Vertex& p = v[8 * k + i];
            EXPECT_NEAR(p.z, levels[k], 1e-12);
            if (i >= 4) EXPECT_GT(std::hypot(p.x, p.y), 0.070) << "outer vertex just outside R";
        }
    }
    // 5 blocks per segment, 3 segments; 4 arcs per level.
    const std::string blocks = dict.substr(dict.find("blocks"), dict.find("edges") - dict.find("blocks"));
    size_t hexes = 0;
    for (size_t at = blocks.find("hex"); at != std::string::npos; at = blocks.find("hex", at + 1)) ++hexes;
    EXPECT_EQ(hexes, 15u);
    size_t arcs = 0;
    for (size_t at = dict.find("arc "); at != std::string::npos; at = dict.find("arc ", at + 1)) ++arcs;
    EXPECT_EQ(arcs, 16u);
    for (const char* patch : {"top", "outlet", "wall"}) EXPECT_NE(dict.find(std::string("    ") + patch + "\n"), std::string::npos);
    EXPECT_TRUE(fs::exists(dir / "Allrun"));
    EXPECT_NE(slurp(dir / "system/controlDict").find("libsinterbedFoam.so"), std::string::npos);
    EXPECT_NE(slurp(dir / "constant/bedProperties").find("bedTop           0.535;"), std::string::npos);
    // The wall polygon (4 x nSquare faces through points on the outer radius)
    // has the pot's true area pi R^2, so no solid volume is squeezed.
    const double Rw = std::hypot(v[4].x, v[4].y);
    const std::string first = blocks.substr(blocks.find("hex"));
    const std::regex cellsRe(R"(\) \((\d+) (\d+) (\d+)\))");
    std::smatch mm;
    ASSERT_TRUE(std::regex_search(first, mm, cellsRe));
    const int nWall = 4 * std::stoi(mm[1]);
    const double pi = std::acos(-1.0);
    EXPECT_NEAR(0.5 * nWall * Rw * Rw * std::sin(2 * pi / nWall), pi * 0.070 * 0.070, 1e-12);
}

TEST(CaseGenerator, SuctionDriveWritesSuctionInletAndOutletPressure)
{
    CaseSpec s;
    s.flow.drive = Drive::Suction;
    s.flow.suction = 9806.65;
    const fs::path dir = freshDir("suction");
    writePotGrateCase(s, dir);
    EXPECT_NE(slurp(dir / "0/U").find("suctionInletVelocity"), std::string::npos);
    EXPECT_NE(slurp(dir / "0/p").find("uniform -9806.65"), std::string::npos);
}

TEST(CaseGenerator, VelocityDriveFixesTheSuperficialVelocityAtTheMouth)
{
    // U is interstitial: the mouth's condition takes the superficial velocity and the
    // porosity field, not a fixedValue of U_s (which delivers alpha U_s where the bed reaches).
    CaseSpec s;
    s.flow.superficialVelocity = 0.68;
    const fs::path dir = freshDir("velocity_inlet");
    writePotGrateCase(s, dir);
    const std::string u = slurp(dir / "0/U");
    const auto top = u.find("    top\n");
    const std::string entry = u.substr(top, u.find('}', top) - top);
    EXPECT_NE(entry.find("type            superficialVelocityInlet;"), std::string::npos) << entry;
    EXPECT_NE(entry.find("superficialVelocity (0 0 -0.68);"), std::string::npos) << entry;
    EXPECT_NE(entry.find("alpha           alpha.air;"), std::string::npos) << entry;
    EXPECT_EQ(entry.find("fixedValue"), std::string::npos) << entry;
}

TEST(CaseRecipe, ReadsMillimetresAndRejectsUnknownKeys)
{
    const fs::path dir = freshDir("recipe");
    fs::create_directories(dir);
    {
        std::ofstream(dir / "ok.toml") << "[pot]\ndiameter_mm = 70\nbed_height_mm = 200\n"
                                          "[flow]\ndrive = \"suction\"\nsuction_mm_h2o = 1000\n";
    }
    const CaseSpec c = loadCaseRecipe(dir / "ok.toml");
    EXPECT_NEAR(c.pot.diameter, 0.070, 1e-15);
    EXPECT_NEAR(c.pot.bedHeight, 0.200, 1e-15);
    EXPECT_EQ(c.flow.drive, Drive::Suction);
    EXPECT_NEAR(c.flow.suction, 9806.65, 1e-9);
    {
        std::ofstream(dir / "typo.toml") << "[pot]\ndiametre_mm = 70\n";
    }
    try {
        loadCaseRecipe(dir / "typo.toml");
        FAIL() << "typo accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("unknown key pot.diametre_mm: allowed diameter_mm"), std::string::npos) << e.what();
    }
    {
        std::ofstream(dir / "text.toml") << "[bed]\nporosity = \"loose\"\n";
    }
    EXPECT_THROW(loadCaseRecipe(dir / "text.toml"), std::invalid_argument);
}

namespace {

// The cells of a written blockMeshDict, summed over its hex blocks (a b c).
double blockCells(const std::string& dict)
{
    const std::string blocks = dict.substr(dict.find("blocks"), dict.find("edges") - dict.find("blocks"));
    const std::regex cellsRe(R"(\) \((\d+) (\d+) (\d+)\))");
    double n = 0;
    for (auto it = std::sregex_iterator(blocks.begin(), blocks.end(), cellsRe); it != std::sregex_iterator(); ++it)
        n += std::stod((*it)[1]) * std::stod((*it)[2]) * std::stod((*it)[3]);
    return n;
}

}  // namespace

TEST(CaseLimits, CellCountEstimateIsTheWrittenMeshs)
{
    CaseSpec s;
    s.pot = pot(0.070, 0.200, 0.040, 0.020);
    s.mesh.cellSize = 0.004;
    s.mesh.axialCellSize = 0.006;
    const fs::path dir = freshDir("cellcount");
    writePotGrateCase(s, dir);
    const double written = blockCells(slurp(dir / "system/blockMeshDict"));
    EXPECT_GT(written, 1000);
    EXPECT_EQ(meshCellCount(s.pot, s.mesh), written);
}

TEST(CaseLimits, MeshBeyondTheCellLimitIsRefusedBeforeWriting)
{
    CaseSpec s;
    s.mesh.cellSize = 1e-12;  // 1e-9 mm: ~1e28 cells, an int overflow in blockMeshDict
    expectRejected(s, "mesh.cell_size_mm = 1e-09:", "more than the limit of 2e+07");
    try {
        validate(s);
    } catch (const std::invalid_argument& e) {
        // The count it names is the pot's volume over the cell volume, within a factor 2
        // (the O-grid's cells are not cubes of the nominal size).
        const std::string msg = e.what();
        std::smatch m;
        ASSERT_TRUE(std::regex_search(msg, m, std::regex(R"(would have ([0-9.e+]+) cells)"))) << msg;
        const double volume = std::acos(-1.0) * 0.07 * 0.07 * 0.565 / 1e-36;
        EXPECT_GT(std::stod(m[1]), 0.5 * volume) << msg;
        EXPECT_LT(std::stod(m[1]), 2.0 * volume) << msg;
    }
    const fs::path dir = freshDir("toofine");
    EXPECT_THROW(writePotGrateCase(s, dir), std::invalid_argument);
    EXPECT_FALSE(fs::exists(dir)) << "nothing written";
    // The limit itself: the finest cell of the 140 x 565 mm pot that stays within it passes,
    // 10 % finer does not.
    s = {};
    double ok = 0.005;
    while (meshCellCount(s.pot, cells(ok * 0.99)) <= limits::maxCells) ok *= 0.99;
    s.mesh.cellSize = ok;
    EXPECT_NO_THROW(validate(s)) << meshCellCount(s.pot, s.mesh);
    s.mesh.cellSize = ok * 0.9;
    EXPECT_THROW(validate(s), std::invalid_argument);
    // A fine axial size alone is caught too.
    s = {};
    s.mesh.axialCellSize = 1e-9;
    expectRejected(s, "mesh.cell_size_mm = 5: allowed larger cells: with axial cells of 1e-06 mm", "more than the limit");
}

TEST(CaseLimits, GeometryOutsidePhysicalRanges)
{
    CaseSpec s;
    s.pot.diameter = 1e297;  // 1e300 mm
    expectRejected(s, "pot.diameter_mm = 1e+300:", "[10, 5000] mm");
    s = {};
    s.pot.bedHeight = 1e297;
    expectRejected(s, "pot.bed_height_mm = 1e+300:", "[10, 5000] mm");
    s = {};
    s.pot.bedHeight = 0.005;
    expectRejected(s, "pot.bed_height_mm = 5:", "[10, 5000] mm");
    s = {};
    s.pot.diameter = std::nan("");
    expectRejected(s, "pot.diameter_mm = nan:", "[10, 5000] mm");
    s = {};
    s.pot.freeboard = std::numeric_limits<double>::infinity();
    expectRejected(s, "pot.freeboard_mm = inf:", "0 or [1, 5000] mm");
    s = {};
    s.pot.plenum = -0.01;
    expectRejected(s, "pot.plenum_mm = -10:", "0 or [1, 5000] mm");
    s = {};
    s.pot.diameter = 5.0;
    s.pot.bedHeight = 5.0;
    s.mesh.cellSize = 0.1;
    EXPECT_NO_THROW(validate(s)) << "the largest pot";
}

TEST(CaseLimits, GasStateOutsideTheAirModelsRange)
{
    CaseSpec s;
    s.flow.temperature = 1e300;
    expectRejected(s, "flow.temperature_k = 1e+300:", "[170, 1900] K");
    s.flow.temperature = 100;
    expectRejected(s, "flow.temperature_k = 100:", "[170, 1900] K");
    s.flow.temperature = std::nan("");
    expectRejected(s, "flow.temperature_k = nan:", "[170, 1900] K");
    s = {};
    s.flow.temperature = 1900;
    EXPECT_NO_THROW(validate(s));
    s = {};
    s.flow.ambientPressure = 1e300;
    expectRejected(s, "flow.ambient_pressure_pa = 1e+300:", "[10000, 1e+06] Pa");
    s = {};
    s.flow.superficialVelocity = 1e300;
    expectRejected(s, "flow.velocity_m_s = 1e+300:", "(0, 30] m/s");
    s.flow.superficialVelocity = std::numeric_limits<double>::infinity();
    expectRejected(s, "flow.velocity_m_s = inf:", "(0, 30] m/s");
    s.flow.superficialVelocity = 0;
    expectRejected(s, "flow.velocity_m_s = 0:", "(0, 30] m/s");
    s = {};
    s.flow.drive = Drive::Suction;
    s.flow.suction = 0.6 * s.flow.ambientPressure;
    expectRejected(s, "flow.suction_mm_h2o = 6199.36:", "at most half the ambient pressure, 5166.14 mm H2O");
    s.flow.suction = std::nan("");
    expectRejected(s, "flow.suction_mm_h2o = nan:", "(0, inf) mm H2O");
    s = {};
    s.flow.rho = 1e300;
    expectRejected(s, "flow.density_kg_m3 = 1e+300:", "[0.01, 100] kg/m3");
    s = {};
    s.flow.effectiveViscosityFactor = std::nan("");
    expectRejected(s, "flow.effective_viscosity_factor = nan:", "(0, 100]");
}

TEST(CaseLimits, NonFiniteBedAndSolverValues)
{
    const double inf = std::numeric_limits<double>::infinity(), nan = std::nan("");
    CaseSpec s;
    s.bed.porosity = nan;
    expectRejected(s, "bed.porosity = nan:", "(0, 1]");
    s = {};
    s.bed.particleDiameter = 1e-9;
    expectRejected(s, "bed.particle_diameter_mm = 1e-06:", "[0.001, 5000] mm");
    s = {};
    s.bed.decayLength = inf;
    expectRejected(s, "bed.decay_length_mm = inf:", "[0.001, 2500] mm");
    s = {};
    s.bed.smoothingWidth = inf;
    expectRejected(s, "bed.smoothing_width = inf:", "[0, 100]");
    s = {};
    s.bed.source = "registry";
    s.bed.bedFile = "bed.h5";
    s.bed.coupling = "two-way";
    s.bed.demTimePerExchange = inf;
    expectRejected(s, "bed.dem_time_per_exchange_s = inf:", "(0, 10] s");
    s.bed.demTimePerExchange = 0.01;
    s.bed.settledDisplacement = nan;
    expectRejected(s, "bed.settled_displacement = nan:", "[0, 1]");
    s = {};
    s.solver.pressureDropTolerance = inf;
    expectRejected(s, "solver.pressure_drop_tolerance = inf:", "[0, 1]");
    s = {};
    s.solver.steady = false;
    s.solver.transientEndTime = 3600;  // the longest run, at a step of 0.1 ms: 3.6e7 steps
    s.solver.transientDeltaT = 1e-4;
    expectRejected(s, "solver.end_time_s = 3600:", "3.6e+07 time steps, more than the limit of 1e+07");
    s.solver.transientEndTime = inf;
    expectRejected(s, "solver.end_time_s = inf:", "(0, 3600] s");
}

TEST(CaseLimits, RecipeCountsMustBeWholeNumbers)
{
    const fs::path dir = freshDir("recipe_int");
    fs::create_directories(dir);
    {
        std::ofstream(dir / "huge.toml") << "[solver]\nmax_iterations = 1e300\n";
    }
    try {
        loadCaseRecipe(dir / "huge.toml");
        FAIL() << "1e300 iterations accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("solver.max_iterations = 1e+300: allowed [1, 1e+09]"),
                  std::string::npos) << e.what();
    }
    {
        std::ofstream(dir / "half.toml") << "[bed]\nsamples_per_particle = 64.5\n";
    }
    EXPECT_THROW(loadCaseRecipe(dir / "half.toml"), std::invalid_argument);
    {
        std::ofstream(dir / "hot.toml") << "[flow]\ntemperature_k = 1e300\n";
    }
    try {
        loadCaseRecipe(dir / "hot.toml");
        FAIL() << "1e300 K accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("hot.toml: flow.temperature_k = 1e+300: allowed [170, 1900] K"), std::string::npos) << e.what();
    }
}

namespace {

void touch(const fs::path& p, const std::string& text = "x")
{
    fs::create_directories(p.parent_path());
    std::ofstream(p) << text;
}

}  // namespace

TEST(CaseFolder, RewritingACaseClearsTheOldRun)
{
    const fs::path dir = freshDir("rerun");
    CaseSpec s;
    s.flow.superficialVelocity = 0.9;
    writePotGrateCase(s, dir);
    // What a run and the user leave in the folder.
    for (const char* f : {"114/U", "114/p", "1e-05/U", "processor0/0/U", "postProcessing/potGrate/summary.json",
                          "log.packedBedFoam", "log.Allrun", "constant/polyMesh/points", "0/phi", "0/alphaPhi",
                          "0/alpha.air", "particleForces.h5", "notes.txt", "1st-try/notes.txt", "VTK/pot_114.vtm"})
        touch(dir / f);
    s.flow.superficialVelocity = 0.5;
    writePotGrateCase(s, dir);
    for (const char* gone : {"114", "1e-05", "processor0", "postProcessing", "log.packedBedFoam", "log.Allrun",
                             "constant/polyMesh", "0/phi", "0/alphaPhi", "0/alpha.air", "particleForces.h5"})
        EXPECT_FALSE(fs::exists(dir / gone)) << gone << " survived the rewrite";
    for (const char* kept : {"notes.txt", "1st-try/notes.txt", "VTK/pot_114.vtm", "system/controlDict"})
        EXPECT_TRUE(fs::exists(dir / kept)) << kept << " was removed";
    EXPECT_NE(slurp(dir / "0/U").find("uniform (0 0 -0.5)"), std::string::npos) << "0/U holds the new velocity";
}

TEST(CaseFolder, AFieldsCaseKeepsTheBedItReadsFrom0)
{
    const fs::path dir = freshDir("rerun_fields");
    CaseSpec s;
    s.bed.source = "fields";
    writePotGrateCase(s, dir);
    for (const char* f : {"0/alpha.air", "0/dp", "0/sphericity", "0/U.particles", "0/phi", "60/U"}) touch(dir / f);
    writePotGrateCase(s, dir);
    for (const char* kept : {"0/alpha.air", "0/dp", "0/sphericity", "0/U.particles"})
        EXPECT_TRUE(fs::exists(dir / kept)) << kept;
    EXPECT_FALSE(fs::exists(dir / "0/phi"));
    EXPECT_FALSE(fs::exists(dir / "60"));
}

TEST(CaseFolder, RefusesANonEmptyFolderThatIsNotACase)
{
    const fs::path dir = freshDir("foreign");
    touch(dir / "thesis.tex");
    touch(dir / "100/results.csv");  // looks like a time folder
    try {
        writePotGrateCase(CaseSpec{}, dir);
        FAIL() << "wrote a case into a folder of someone's files";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find(dir.string()), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("not a sinterbed case"), std::string::npos) << e.what();
    }
    EXPECT_TRUE(fs::exists(dir / "thesis.tex"));
    EXPECT_TRUE(fs::exists(dir / "100/results.csv"));
    EXPECT_FALSE(fs::exists(dir / "system"));
    // An empty folder, or one holding only the lock of `sinterbed flow`, is fine.
    const fs::path empty = freshDir("empty");
    touch(empty / ".sinterbed.lock", "");
    EXPECT_NO_THROW(writePotGrateCase(CaseSpec{}, empty));
    // A file is not a folder.
    const fs::path file = freshDir("file");
    touch(file);
    EXPECT_THROW(writePotGrateCase(CaseSpec{}, file), std::invalid_argument);
}

TEST(CaseFolder, TheBedIsCopiedInAndReferredToRelatively)
{
    const fs::path src = freshDir("bed_source");
    touch(src / "bed.h5", "a bed");
    touch(src / "checkpoint.h5", "a checkpoint");
    const fs::path dir = freshDir("bed_case");
    CaseSpec s;
    s.bed.source = "registry";
    s.bed.bedFile = (src / "bed.h5").string();
    s.bed.coupling = "two-way";
    s.buildDir = "/opt/some/build";
    writePotGrateCase(s, dir);
    EXPECT_EQ(slurp(dir / "constant/bed.h5"), "a bed");
    EXPECT_EQ(slurp(dir / "constant/checkpoint.h5"), "a checkpoint") << "the checkpoint beside the bed";
    const std::string control = slurp(dir / "system/controlDict");
    EXPECT_NE(control.find("bedFile         \"<constant>/bed.h5\""), std::string::npos) << control;
    EXPECT_NE(control.find("checkpointFile  \"<constant>/checkpoint.h5\""), std::string::npos) << control;
    // Nothing of the writing machine's folders is used: not the bed's, not the case's, not
    // the build's (named in Allrun's hint for a missing solver only).
    for (const char* f : {"system/controlDict", "system/fvSolution", "constant/bedProperties", "Allclean"}) {
        EXPECT_EQ(slurp(dir / f).find(src.string()), std::string::npos) << f;
        EXPECT_EQ(slurp(dir / f).find(dir.string()), std::string::npos) << f;
        EXPECT_EQ(slurp(dir / f).find("/opt/some/build"), std::string::npos) << f;
    }
    const std::string allrun = slurp(dir / "Allrun");
    EXPECT_EQ(allrun.find("export PATH=\"/opt"), std::string::npos) << allrun;
    EXPECT_NE(allrun.find("command -v packedBedFoam"), std::string::npos) << allrun;
    EXPECT_NE(allrun.find("sinterbed-env.sh"), std::string::npos) << allrun;
    EXPECT_TRUE(fs::exists(dir / "case.foam"));
    EXPECT_EQ(fs::file_size(dir / "case.foam"), 0u);
    // Rewritten as a one-way case: the checkpoint copy goes; as a prescribed bed, the bed too.
    s.bed.coupling = "one-way";
    writePotGrateCase(s, dir);
    EXPECT_TRUE(fs::exists(dir / "constant/bed.h5"));
    EXPECT_FALSE(fs::exists(dir / "constant/checkpoint.h5"));
    s.bed.source = "prescribed";
    writePotGrateCase(s, dir);
    EXPECT_FALSE(fs::exists(dir / "constant/bed.h5"));
    // The case's own copy, or the old run's moved bed, as the new bed.
    touch(dir / "bedCoupled.h5", "the moved bed");
    s.bed.source = "registry";
    s.bed.bedFile = (dir / "bedCoupled.h5").string();
    writePotGrateCase(s, dir);
    EXPECT_EQ(slurp(dir / "constant/bed.h5"), "the moved bed");
    s.bed.bedFile = (dir / "constant/bed.h5").string();
    writePotGrateCase(s, dir);
    EXPECT_EQ(slurp(dir / "constant/bed.h5"), "the moved bed");
    // A missing bed is an error naming it.
    s.bed.bedFile = (src / "nothing.h5").string();
    try {
        writePotGrateCase(s, freshDir("bed_missing"));
        FAIL() << "a missing bed accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("nothing.h5"), std::string::npos) << e.what();
    }
}

TEST(CaseRecipe, BedFilesAreRelativeToTheRecipe)
{
    const fs::path dir = freshDir("recipe_bed");
    fs::create_directories(dir);
    std::ofstream(dir / "r.toml") << "[bed]\nsource = \"registry\"\nbed_file = \"beds/bed.h5\"\n";
    const fs::path cwd = fs::current_path();
    fs::current_path(fs::temp_directory_path());  // not the recipe's folder
    const CaseSpec c = loadCaseRecipe(dir / "r.toml");
    fs::current_path(cwd);
    EXPECT_EQ(fs::path(c.bed.bedFile), (dir / "beds/bed.h5").lexically_normal());
}

namespace {

// The bedProperties a spec writes.
std::string bedPropertiesOf(const CaseSpec& s, const std::string& name)
{
    const fs::path dir = freshDir(name);
    writePotGrateCase(s, dir);
    return slurp(dir / "constant/bedProperties");
}

// The text of sub-dictionary NAME { ... } in a dictionary.
std::string subDict(const std::string& dict, const std::string& name)
{
    const auto at = dict.find("\n" + name + "\n{");
    if (at == std::string::npos) return "";
    return dict.substr(at, dict.find('}', at) - at);
}

}  // namespace

TEST(CaseDrag, GidaspowIsTheDefault)
{
    const std::string bed = bedPropertiesOf(CaseSpec{}, "drag_default");
    EXPECT_NE(bed.find("dragModel        Gidaspow;"), std::string::npos) << bed;
    EXPECT_NE(subDict(bed, "GidaspowCoeffs").find("switching    sharp;"), std::string::npos) << bed;
}

TEST(CaseDrag, EachLawWritesItsDictionary)
{
    CaseSpec s;
    s.pot.diameter = 0.070;
    s.flow.drag = "EisfeldSchnitzlein";
    std::string bed = bedPropertiesOf(s, "drag_es");
    EXPECT_NE(bed.find("dragModel        EisfeldSchnitzlein;"), std::string::npos) << bed;
    // The wall correction's D is the pot's, in m.
    EXPECT_NE(subDict(bed, "EisfeldSchnitzleinCoeffs").find("potDiameter  0.07;"), std::string::npos) << bed;
    EXPECT_EQ(bed.find("GidaspowCoeffs"), std::string::npos) << bed;

    s.flow.drag = "BeetstraVanDerHoefKuipers";
    bed = bedPropertiesOf(s, "drag_bvk");
    EXPECT_NE(bed.find("dragModel        BeetstraVanDerHoefKuipers;"), std::string::npos) << bed;
    EXPECT_EQ(bed.find("Coeffs\n{"), std::string::npos) << "the law takes no constants: " << bed;

    s.flow.drag = "Ergun";
    bed = bedPropertiesOf(s, "drag_ergun");
    EXPECT_NE(subDict(bed, "ErgunCoeffs").find("preset       ergun;"), std::string::npos) << bed;
    s.flow.ergunPreset = "macdonaldRough";
    bed = bedPropertiesOf(s, "drag_rough");
    EXPECT_NE(subDict(bed, "ErgunCoeffs").find("preset       macdonaldRough;"), std::string::npos) << bed;
    s.flow.ergunPreset.clear();
    s.flow.ergunA = 200;
    s.flow.ergunB = 2.5;
    bed = bedPropertiesOf(s, "drag_ab");
    const std::string coeffs = subDict(bed, "ErgunCoeffs");
    EXPECT_NE(coeffs.find("A            200;"), std::string::npos) << bed;
    EXPECT_NE(coeffs.find("B            2.5;"), std::string::npos) << bed;
    EXPECT_EQ(coeffs.find("preset"), std::string::npos) << bed;
}

TEST(CaseDrag, BadLawsAndConstantsAreRefusedNamingWhatIsAllowed)
{
    CaseSpec s;
    s.flow.drag = "Stokes";
    expectRejected(s, "flow.drag = \"Stokes\"", "\"Gidaspow\", \"Ergun\", \"BeetstraVanDerHoefKuipers\", \"EisfeldSchnitzlein\"");
    s.flow.drag = "Ergun";
    s.flow.ergunPreset = "kozeny";
    expectRejected(s, "flow.ergun_preset = \"kozeny\"", "\"ergun\", \"macdonaldSmooth\", \"macdonaldRough\"");
    s.flow.ergunPreset = "ergun";
    s.flow.ergunA = 150;
    expectRejected(s, "flow.ergun_preset = \"ergun\": allowed a preset or flow.ergun_A and flow.ergun_B", "not both");
    s.flow.ergunPreset.clear();
    expectRejected(s, "flow.ergun_A = 150: allowed only together with flow.ergun_B", "both A and B");
    s.flow.ergunB = 1.75;
    s.flow.ergunA = -150;
    expectRejected(s, "flow.ergun_A = -150:", "(0, inf)");
    s.flow.ergunA = 150;
    s.flow.ergunB = -1;
    expectRejected(s, "flow.ergun_B = -1:", "[0, inf)");
    s.flow.ergunB = 1.75;
    EXPECT_NO_THROW(validate(s));
    s.flow.drag = "Gidaspow";
    expectRejected(s, "flow.ergun_A = 150: allowed only with flow.drag = \"Ergun\"", "not with flow.drag = \"Gidaspow\"");

    CaseSpec w;
    w.flow.drag = "EisfeldSchnitzlein";
    w.bed.radialProfile = "exponential";
    expectRejected(w, "bed.radial_profile = \"exponential\": allowed \"none\" with flow.drag = \"EisfeldSchnitzlein\"",
                   "count twice");
    w.bed.radialProfile = "none";
    w.bed.switching = "blended";
    expectRejected(w, "bed.switching = \"blended\"", "not with flow.drag = \"EisfeldSchnitzlein\"");
}

TEST(CaseDrag, RecipeKeys)
{
    const fs::path dir = freshDir("drag_recipe");
    fs::create_directories(dir);
    std::ofstream(dir / "ergun.toml") << "[flow]\ndrag = \"Ergun\"\nergun_A = 180\nergun_B = 1.8\n";
    const CaseSpec c = loadCaseRecipe(dir / "ergun.toml");
    EXPECT_EQ(c.flow.drag, "Ergun");
    ASSERT_TRUE(c.flow.ergunA && c.flow.ergunB);
    EXPECT_EQ(*c.flow.ergunA, 180);
    EXPECT_EQ(*c.flow.ergunB, 1.8);
    EXPECT_TRUE(c.flow.ergunPreset.empty());
    std::ofstream(dir / "preset.toml") << "[flow]\ndrag = \"Ergun\"\nergun_preset = \"macdonaldSmooth\"\n";
    EXPECT_EQ(loadCaseRecipe(dir / "preset.toml").flow.ergunPreset, "macdonaldSmooth");
    std::ofstream(dir / "bad.toml") << "[flow]\ndrag = \"ergun\"\n";
    try {
        loadCaseRecipe(dir / "bad.toml");
        FAIL() << "a lower-case law name accepted";
    } catch (const std::invalid_argument& e) {
        EXPECT_NE(std::string(e.what()).find("flow.drag = \"ergun\": allowed \"Gidaspow\", \"Ergun\""), std::string::npos)
            << e.what();
    }
}

TEST(CaseRecipe, SteadyMustBeATomlBoolean)
{
    const fs::path dir = freshDir("recipe_bool");
    fs::create_directories(dir);
    {
        std::ofstream(dir / "one.toml") << "[solver]\nsteady = 1\n";
        std::ofstream(dir / "text.toml") << "[solver]\nsteady = \"true\"\n";
        std::ofstream(dir / "false.toml") << "[solver]\nsteady = false\n";
    }
    for (const char* name : {"one.toml", "text.toml"}) {
        try {
            loadCaseRecipe(dir / name);
            ADD_FAILURE() << name << ": accepted";
        } catch (const std::invalid_argument& e) {
            const std::string msg = e.what();
            EXPECT_NE(msg.find(std::string("solver.steady = ") + (name == std::string("one.toml") ? "1" : "\"true\"") +
                               ": allowed true or false"),
                      std::string::npos)
                << name << ": " << msg;
        }
    }
    EXPECT_FALSE(loadCaseRecipe(dir / "false.toml").solver.steady);
}

TEST(CaseLimits, SuperficialVelocityIsCheckedWhateverTheDrive)
{
    CaseSpec s;
    s.flow.drive = Drive::Suction;
    for (double v : {std::nan(""), std::numeric_limits<double>::infinity(), -1.0, 1e300, -1e300}) {
        s.flow.superficialVelocity = v;
        expectRejected(s, "flow.velocity_m_s = ", "(0, 30] m/s");
    }
    s.flow.superficialVelocity = 30;
    EXPECT_NO_THROW(validate(s));
}

TEST(CaseLimits, TwoWaySettingsAreCheckedWithOneWayCouplingToo)
{
    CaseSpec base;
    ASSERT_EQ(base.bed.coupling, "one-way");
    CaseSpec s = base;
    s.bed.demTimePerExchange = -1;
    expectRejected(s, "bed.dem_time_per_exchange_s = -1:", "(0, 10] s");
    s.bed.demTimePerExchange = 1e300;
    expectRejected(s, "bed.dem_time_per_exchange_s = 1e+300:", "(0, 10] s");
    s.bed.demTimePerExchange = std::nan("");
    expectRejected(s, "bed.dem_time_per_exchange_s = nan:", "(0, 10] s");
    s = base;
    s.bed.maxExchanges = 0;
    expectRejected(s, "bed.max_exchanges = 0:", "a whole number, [1, 1e+09]");
    s = base;
    s.bed.couplingInterval = -1;
    expectRejected(s, "bed.coupling_interval = -1:", "a whole number, [1, 1e+09]");
    s = base;
    s.bed.settledDisplacement = std::numeric_limits<double>::infinity();
    expectRejected(s, "bed.settled_displacement = inf:", "[0, 1]");
    s.bed.settledDisplacement = 1e300;
    expectRejected(s, "bed.settled_displacement = 1e+300:", "[0, 1]");
}

TEST(CaseLimits, AFreeboardOrPlenumIsNoneOrAtLeastAMillimetre)
{
    CaseSpec s;
    s.pot.plenum = 1e-303;  // 1e-300 mm
    expectRejected(s, "pot.plenum_mm = 1e-300:", "0 or [1, 5000] mm");
    s.pot.plenum = 0.0009;
    expectRejected(s, "pot.plenum_mm = 0.9:", "0 or [1, 5000] mm");
    s = {};
    s.pot.freeboard = 1e-303;
    expectRejected(s, "pot.freeboard_mm = 1e-300:", "0 or [1, 5000] mm");
    for (double h : {0.0, 0.001, 0.05}) {
        s = {};
        s.pot.freeboard = h;
        s.pot.plenum = h;
        EXPECT_NO_THROW(validate(s)) << h << " m";
    }
}

TEST(CaseLimits, MeshSolverBedAndGasValuesHaveAPhysicalRangeWhateverIsRead)
{
    CaseSpec base;
    ASSERT_TRUE(base.solver.steady);
    ASSERT_EQ(base.flow.density, "meanBedPressure");
    ASSERT_EQ(base.bed.radialProfile, "none");
    CaseSpec s = base;
    s.mesh.axialCellSize = 1e297;  // 1e300 mm
    expectRejected(s, "mesh.axial_cell_size_mm = 1e+300:", "at most the bed height (pot.bed_height_mm = 535)");
    s = base;
    s.solver.transientEndTime = 1e300;
    expectRejected(s, "solver.end_time_s = 1e+300:", "(0, 3600] s");
    s = base;
    s.solver.transientDeltaT = 1e-300;
    expectRejected(s, "solver.delta_t_s = 1e-300:", "[1e-09, 1] s");
    s.solver.transientDeltaT = 1e300;
    expectRejected(s, "solver.delta_t_s = 1e+300:", "[1e-09, 1] s");
    s = base;
    s.solver.transientDeltaT = 0.6;  // beyond end_time 0.5 s
    expectRejected(s, "solver.delta_t_s = 0.6:", "at most solver.end_time_s = 0.5");
    s = base;
    s.solver.pressureDropTolerance = 1e300;
    expectRejected(s, "solver.pressure_drop_tolerance = 1e+300:", "[0, 1]");
    s = base;
    s.solver.residualTolerance = 1e300;
    expectRejected(s, "solver.residual_tolerance = 1e+300:", "[0, 1]");
    s = base;
    s.bed.smoothingWidth = 1e300;
    expectRejected(s, "bed.smoothing_width = 1e+300:", "[0, 100]");
    s = base;
    s.bed.decayLength = 1e297;
    expectRejected(s, "bed.decay_length_mm = 1e+300:", "[0.001, 2500] mm");
    s.bed.decayLength = 0.0701;  // beyond the 140 mm pot's radius
    expectRejected(s, "bed.decay_length_mm = 70.1:", "at most the pot's radius, 70 mm");
    s = base;
    s.flow.rho = 1e-300;
    expectRejected(s, "flow.density_kg_m3 = 1e-300:", "[0.01, 100] kg/m3");
    // the edges of the ranges are allowed
    s = base;
    s.mesh.axialCellSize = base.pot.bedHeight;
    s.solver.transientEndTime = 3600;
    s.solver.transientDeltaT = 1;
    s.solver.pressureDropTolerance = 1;
    s.solver.residualTolerance = 0;
    s.bed.smoothingWidth = 100;
    s.bed.decayLength = 0.07;
    s.flow.rho = 0.01;
    EXPECT_NO_THROW(validate(s));
}

TEST(CaseRecipe, TextValuesAreShownEscapedAndCut)
{
    const fs::path dir = freshDir("recipe_text");
    fs::create_directories(dir);
    const std::string longWord(100 * 1024, 'x');
    {
        std::ofstream(dir / "escape.toml") << "[flow]\ndrive = \"a\\u001b[31mred\"\n";
        std::ofstream(dir / "long.toml") << "[bed]\nradial_profile = \"" << longWord << "\"\n";
        std::ofstream(dir / "key.toml") << "[pot]\n\"a\\u001bkey\" = 1\n";
    }
    auto message = [&](const char* name) {
        try {
            loadCaseRecipe(dir / name);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what());
        }
        ADD_FAILURE() << name << ": accepted";
        return std::string();
    };
    const std::string escaped = message("escape.toml");
    EXPECT_NE(escaped.find("flow.drive = \"a\\u001b[31mred\""), std::string::npos) << escaped;
    EXPECT_EQ(escaped.find('\x1b'), std::string::npos) << escaped;
    const std::string cut = message("long.toml");
    EXPECT_NE(cut.find("bed.radial_profile = \"xxx"), std::string::npos) << cut.substr(0, 200);
    EXPECT_NE(cut.find("(102400 characters)"), std::string::npos) << cut.substr(0, 200);
    EXPECT_LT(cut.size(), 400u) << cut.substr(0, 200);
    const std::string key = message("key.toml");
    EXPECT_NE(key.find("unknown key pot.a\\u001bkey"), std::string::npos) << key;
    EXPECT_EQ(key.find('\x1b'), std::string::npos) << key;
    // the messages validate() makes of a spec built in code, too
    CaseSpec s;
    s.bed.coupling = std::string("two\0way", 7);
    expectRejected(s, "bed.coupling = \"two\\u0000way\"", "\"one-way\", \"two-way\"");
    s = {};
    s.flow.drag = "Ergun\x1b";
    expectRejected(s, "flow.drag = \"Ergun\\u001b\"", "\"Gidaspow\"");
}
