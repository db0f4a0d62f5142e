// The LAMMPS engine's translation: the damping coefficient, the refusals, the deck's
// coefficients and pour batches, and the reading back of a dump. (The pour itself, LAMMPS
// against this engine, is tests/app/test_lammps_engine.py.)
#include "sinterbed/dem/lammps/lammps_deck.hpp"
#include "sinterbed/dem/lammps/lammps_dump.hpp"
#include "sinterbed/dem/lammps/lammps_mapping.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <regex>
#include <sstream>

using namespace sinterbed::dem;
namespace fs = std::filesystem;

namespace {

// A bead pour with the laws both engines have; each refusal test edits one line.
const std::string kShared = R"(seed = 5
[[materials]]
name = "glass"
density = 2500
youngs_modulus = 5e6
poisson_ratio = 0.25
[[materials]]
name = "steel"
density = 7850
youngs_modulus = 2e11
poisson_ratio = 0.3
[[interactions]]
materials = ["glass", "glass"]
pairs = "particle-particle"
normal = "hertz"
tangential = "history"
rolling = "none"
adhesion = "none"
restitution = 0.5
friction = 0.4
[[interactions]]
materials = ["glass", "steel"]
pairs = "particle-wall"
normal = "hertz"
tangential = "history"
rolling = "none"
adhesion = "none"
restitution = 0.3
friction = 0.2
[pot]
diameter = 0.03
height = 0.08
wall_material = "steel"
grid_material = "steel"
[particles]
material = "glass"
sieve = [ { lower = 0.002, upper = 0.004, mass_fraction = 1.0 } ]
[pour]
mass_rate = 0.05
batch_interval = 0.01
target_count = 400
zone_bottom = 0.05
[engine]
kind = "lammps"
)";

std::string replaced(std::string text, const std::string& from, const std::string& to)
{
    const auto at = text.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return text.replace(at, from.size(), to);
}

// The one reason the engine gives, which must name the field and the value.
std::string onlyReason(const std::string& recipe)
{
    const auto why = lammps::unsupportedOnLammps(parseRecipe(recipe, "r.toml"));
    EXPECT_EQ(why.size(), 1u);
    return why.empty() ? std::string() : why[0];
}

fs::path freshDir(const std::string& name)
{
    const fs::path d = fs::temp_directory_path() / ("sinterbed_lammps_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(d);
    return d;
}

struct Atom {
    double d, rho, x, y, z;
};

std::vector<Atom> readBatch(const fs::path& p)
{
    std::ifstream in(p);
    std::string line;
    std::vector<Atom> out;
    bool atoms = false;
    while (std::getline(in, line)) {
        if (line.rfind("Atoms", 0) == 0) {
            atoms = true;
            continue;
        }
        if (line.rfind("Velocities", 0) == 0) break;
        if (!atoms || line.empty()) continue;
        std::istringstream s(line);
        int id, type;
        Atom a{};
        s >> id >> type >> a.d >> a.rho >> a.x >> a.y >> a.z;
        out.push_back(a);
    }
    return out;
}

} // namespace

TEST(LammpsEngine, TsujiCoefficientGivesTheHertzLawsDamping)
{
    // LAMMPS' tsuji damping alpha(c) sqrt(m* k_n a), k_n = 4/3 E*, equals the Hertz law's
    // 2 sqrt(5/6) |beta| sqrt(2 E* a m*) when alpha = sqrt(5) |beta|.
    for (double e : {0.05, 0.1, 0.3, 0.5, 0.77, 0.95}) {
        const double l = std::log(e), beta = l / std::sqrt(l * l + M_PI * M_PI);
        const double c = lammps::tsujiCoefficientFor(e);
        const double hertz = 2 * std::sqrt(5.0 / 6.0) * std::abs(beta) * std::sqrt(2.0);
        EXPECT_NEAR(lammps::tsujiAlpha(c) * std::sqrt(4.0 / 3.0), hertz, 1e-9) << e;
    }
    // e = 0.1: the root lies just below zero; a LAMMPS head-on collision given c = -0.011139
    // rebounds at 0.0998 (the peer sinter benchmark's measurement), where c = e = 0.1 gives 0.235.
    EXPECT_NEAR(lammps::tsujiCoefficientFor(0.1), -0.011139, 2e-6);
}

TEST(LammpsEngine, SharedLawsAreAccepted)
{
    EXPECT_TRUE(lammps::unsupportedOnLammps(parseRecipe(kShared, "r.toml")).empty());
    EXPECT_NO_THROW(lammps::requireLammpsSupport(parseRecipe(kShared, "r.toml")));
}

TEST(LammpsEngine, EachLawLammpsLacksIsRefusedByName)
{
    const std::string pp = "normal = \"hertz\"\ntangential = \"history\"\nrolling = \"none\"\nadhesion = \"none\"\n"
                           "restitution = 0.5";
    struct Case {
        std::string to, mustName;
    } cases[] = {
        {"normal = \"linear-size\"\ntangential = \"history\"\nrolling = \"none\"\nadhesion = \"none\"\nrestitution = 0.5",
         "normal = \"linear-size\""},
        {"normal = \"linear-hysteretic\"\ntangential = \"history\"\nrolling = \"none\"\nadhesion = \"none\"\n"
         "restitution = 0.5",
         "normal = \"linear-hysteretic\""},
        {"normal = \"hertz\"\ntangential = \"history\"\nrolling = \"constant-torque\"\nadhesion = \"none\"\n"
         "restitution = 0.5\nrolling_friction = 0.1",
         "rolling = \"constant-torque\""},
        {"normal = \"hertz\"\ntangential = \"history\"\nrolling = \"elastic-plastic\"\nadhesion = \"none\"\n"
         "restitution = 0.5\nrolling_friction = 0.1",
         "rolling = \"elastic-plastic\""},
        {"normal = \"hertz\"\ntangential = \"history\"\nrolling = \"none\"\nadhesion = \"force-fraction\"\n"
         "adhesion_params = { force_fraction = 0.1, distance = 0.0001 }\nrestitution = 0.5",
         "adhesion = \"force-fraction\""},
        {"normal = \"hertz\"\ntangential = \"history\"\nrolling = \"none\"\nadhesion = \"jkr-simplified\"\n"
         "adhesion_params = { cohesion_energy_density = 1000.0 }\nrestitution = 0.5",
         "adhesion = \"jkr-simplified\""},
        {"normal = \"hertz\"\ntangential = \"history\"\nrolling = \"none\"\nadhesion = \"linear-cohesion\"\n"
         "adhesion_params = { pull_off_force = 0.001, pull_off_distance = 0.0001 }\nrestitution = 0.5",
         "adhesion = \"linear-cohesion\""},
    };
    for (const auto& c : cases) {
        const std::string why = onlyReason(replaced(kShared, pp, c.to));
        EXPECT_NE(why.find("interactions[0] (particle-particle) " + c.mustName), std::string::npos) << why;
        EXPECT_NE(why.find("allowed with engine.kind = \"lammps\""), std::string::npos) << why;
    }
    // Outside the contact laws.
    EXPECT_NE(onlyReason(replaced(kShared, "[engine]", "[embedding]\nenabled = true\noverlap_of_radius = 0.2\n[engine]"))
                  .find("embedding.enabled = true"),
              std::string::npos);
    EXPECT_NE(onlyReason(replaced(kShared, "[engine]", "[output]\nsnapshot_interval = 0.01\n[engine]"))
                  .find("output.snapshot_interval = 0.01"),
              std::string::npos);
    EXPECT_NE(onlyReason(replaced(kShared, "[engine]", "[settle]\nfast_mass_fraction = 0.001\n[engine]"))
                  .find("settle.fast_mass_fraction = 0.001"),
              std::string::npos);
    EXPECT_NE(onlyReason(replaced(kShared, "poisson_ratio = 0.25", "poisson_ratio = 0.25\nliquid_fraction = 0.01"))
                  .find("liquid_fraction = 0.01"),
              std::string::npos);
    EXPECT_NE(onlyReason(replaced(kShared, "poisson_ratio = 0.25",
                                  "poisson_ratio = 0.25\n[materials.shape]\nkind = \"platonic\"\nsolid = \"cube\""))
                  .find("shape.kind = \"platonic\""),
              std::string::npos);
    // Several at once are all listed, in one error that names the file.
    const std::string two = replaced(replaced(kShared, "normal = \"hertz\"", "normal = \"linear-size\""), "[engine]",
                                     "[embedding]\nenabled = true\noverlap_of_radius = 0.2\n[engine]");
    try {
        lammps::requireLammpsSupport(parseRecipe(two, "r.toml"));
        ADD_FAILURE() << "not refused";
    } catch (const RecipeError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("r.toml"), std::string::npos) << m;
        EXPECT_NE(m.find("2 reason(s)"), std::string::npos) << m;
    }
}

TEST(LammpsEngine, EngineTableIsValidated)
{
    EXPECT_THROW(parseRecipe(replaced(kShared, "kind = \"lammps\"", "kind = \"yade\""), "r.toml"), RecipeError);
    EXPECT_THROW(parseRecipe(replaced(kShared, "kind = \"lammps\"", "kind = \"lammps\"\nranks = 0"), "r.toml"),
                 RecipeError);
    // MPI ranks are refused on this engine rather than ignored.
    EXPECT_THROW(parseRecipe(replaced(kShared, "kind = \"lammps\"", "kind = \"sinterbed\"\nranks = 2"), "r.toml"),
                 RecipeError);
    EXPECT_EQ(parseRecipe(replaced(kShared, "kind = \"lammps\"", "kind = \"lammps\"\nranks = 3"), "r.toml").engine.ranks,
              3);
}

TEST(LammpsEngine, DeckCarriesThePairsCoefficients)
{
    const Recipe r = parseRecipe(kShared, "r.toml");
    const fs::path dir = freshDir("coeff");
    lammps::writeLammpsDeck(r, 1e-5, dir);
    std::ifstream in(dir / "in.pack");
    std::stringstream ss;
    ss << in.rdbuf();
    const std::string deck = ss.str();
    // glass-glass: E* = E / (2 (1 - nu^2)), G* = E / (4 (2 - nu)(1 + nu)) for one material.
    const double E = 5e6, nu = 0.25;
    const double Estar = E / (2 * (1 - nu * nu)), Gstar = E / (2 * (1 + nu)) / (2 * (2 - nu));
    std::smatch m;
    ASSERT_TRUE(std::regex_search(deck, m, std::regex(R"(pair_coeff +\* \* hertz (\S+) (\S+) tangential mindlin (\S+) (\S+) (\S+) damping tsuji)")))
        << deck;
    EXPECT_NEAR(std::stod(m[1]), 4.0 / 3.0 * Estar, 1e-6 * Estar);
    EXPECT_NEAR(std::stod(m[2]), lammps::tsujiCoefficientFor(0.5), 1e-9);
    EXPECT_NEAR(std::stod(m[3]), 8 * Gstar, 1e-6 * Gstar);
    EXPECT_NEAR(std::stod(m[4]), std::sqrt(4 * Gstar / Estar), 1e-9);
    EXPECT_NEAR(std::stod(m[5]), 0.4, 1e-12);
    // The walls take the particle-wall entry (e 0.3, mu 0.2) with glass against steel.
    const double Ew = 1.0 / ((1 - nu * nu) / E + (1 - 0.09) / 2e11);
    ASSERT_TRUE(std::regex_search(deck, m, std::regex(R"(fix cylinder all wall/gran granular hertz (\S+) (\S+) tangential mindlin \S+ \S+ (\S+) damping tsuji zcylinder (\S+))")));
    EXPECT_NEAR(std::stod(m[1]), 4.0 / 3.0 * Ew, 1e-6 * Ew);
    EXPECT_NEAR(std::stod(m[2]), lammps::tsujiCoefficientFor(0.3), 1e-9);
    EXPECT_NEAR(std::stod(m[3]), 0.2, 1e-12);
    EXPECT_NEAR(std::stod(m[4]), 0.015, 1e-12);
    EXPECT_NE(deck.find("timestep        1.0000000000000001e-05"), std::string::npos);
    fs::remove_all(dir);
}

TEST(LammpsEngine, BatchesHoldTheTargetInsideTheZoneWithoutOverlaps)
{
    const Recipe r = parseRecipe(kShared, "r.toml");
    const fs::path dir = freshDir("batches");
    const double dt = 1e-5;
    const auto s = lammps::writeLammpsDeck(r, dt, dir);
    EXPECT_EQ(s.particlesPrepared, 400u);
    EXPECT_NEAR(s.batchInterval, 0.01, 0.5 * dt);
    // A block lasts at least the fall through the zone (from 1 m/s over 0.05 .. 0.08 - 0.6 d_max).
    const double h = r.pour.zoneTop - r.pour.zoneBottom, fall = (std::sqrt(1 + 2 * 9.81 * h) - 1) / 9.81;
    EXPECT_GE(s.blockBatches * s.batchInterval, fall);
    EXPECT_LT((s.blockBatches - 1) * s.batchInterval, fall);
    std::size_t n = 0;
    double mass = 0;
    std::vector<std::pair<Atom, std::size_t>> block; // this block's particles and their batch
    for (std::size_t k = 1; k <= s.batches; ++k) {
        if ((k - 1) % s.blockBatches == 0) block.clear();
        const auto atoms = readBatch(dir / "batches" / ("batch_" + std::to_string(k) + ".data"));
        for (std::size_t i = 0; i < atoms.size(); ++i) {
            const Atom& a = atoms[i];
            const double rad = 0.5 * a.d;
            EXPECT_GE(a.d, 0.002 - 1e-15);
            EXPECT_LE(a.d, 0.004 + 1e-15);
            EXPECT_LE(std::hypot(a.x, a.y) + rad, r.pour.zoneRadius + 1e-12);
            EXPECT_GE(a.z - rad, r.pour.zoneBottom - 1e-12);
            EXPECT_LE(a.z + rad, r.pour.zoneTop + 1e-12);
            for (std::size_t j = 0; j < i; ++j) {
                const Atom& b = atoms[j];
                EXPECT_GE(std::hypot(a.x - b.x, a.y - b.y, a.z - b.z), rad + 0.5 * b.d - 1e-12);
            }
            // Clear of the block's earlier batches where free fall has taken them.
            for (const auto& [b, kb] : block) {
                const double t = (k - kb) * s.batchInterval, zb = b.z - t - 0.5 * 9.81 * t * t;
                EXPECT_GE(std::hypot(a.x - b.x, a.y - b.y, a.z - zb), rad + 0.5 * b.d - 1e-12) << k << " " << kb;
            }
            mass += a.rho * M_PI / 6 * a.d * a.d * a.d;
            ++n;
        }
        for (const auto& a : atoms) block.emplace_back(a, k);
    }
    EXPECT_EQ(n, 400u);
    EXPECT_NEAR(mass, s.massPrepared, 1e-12 * mass);
    // The mass rate: no batch holds more than the rate owes it (plus one particle).
    EXPECT_LE(mass, 0.05 * s.batches * s.batchInterval + 2500 * M_PI / 6 * 0.004 * 0.004 * 0.004);
    fs::remove_all(dir);
}

TEST(LammpsEngine, DumpIsReadBackAndBadDumpsAreNamed)
{
    const fs::path dir = freshDir("dump");
    fs::create_directories(dir);
    const std::string head = "ITEM: TIMESTEP\n1200\nITEM: NUMBER OF ATOMS\n2\nITEM: BOX BOUNDS ff ff ff\n-1 1\n-1 1\n0 1\n";
    std::ofstream(dir / "ok.dump") << head
                                   << "ITEM: ATOMS id type radius mass x y z vx vy vz omegax omegay omegaz\n"
                                      "1 1 0.001 1e-5 0.1 0.2 0.3 1 2 3 4 5 6\n"
                                      "2 1 0.002 8e-5 -0.1 -0.2 0.5 0 0 0 0 0 -1\n";
    const auto d = lammps::readDump(dir / "ok.dump");
    EXPECT_EQ(d.timestep, 1200u);
    ASSERT_EQ(d.atoms.size(), 2u);
    EXPECT_EQ(d.atoms[1].id, 2u);
    EXPECT_DOUBLE_EQ(d.atoms[1].radius, 0.002);
    EXPECT_DOUBLE_EQ(d.atoms[0].x.z(), 0.3);
    EXPECT_DOUBLE_EQ(d.atoms[0].v.y(), 2.0);
    EXPECT_DOUBLE_EQ(d.atoms[1].omega.z(), -1.0);
    auto message = [&](const std::string& body) {
        std::ofstream(dir / "bad.dump") << head << body;
        try {
            lammps::readDump(dir / "bad.dump");
        } catch (const DemError& e) {
            return std::string(e.what());
        }
        return std::string("accepted");
    };
    EXPECT_NE(message("ITEM: ATOMS id type radius x y z vx vy vz omegax omegay omegaz\n").find("no column \"mass\""),
              std::string::npos);
    EXPECT_NE(message("ITEM: ATOMS id type radius mass x y z vx vy vz omegax omegay omegaz\n1 1 0.001 1e-5 0 0 0 0 0 0 0 0 0\n")
                  .find("2 atoms announced, 1 found"),
              std::string::npos);
    EXPECT_NE(message("ITEM: ATOMS id type radius mass x y z vx vy vz omegax omegay omegaz\n1 1 0.001 1e-5 0 0 abc 0 0 0 0 0 0\n"
                      "2 1 0.001 1e-5 0 0 0 0 0 0 0 0 0\n")
                  .find("\"abc\" is not a number"),
              std::string::npos);
    EXPECT_NE(message("").find("no ITEM: ATOMS"), std::string::npos);
    fs::remove_all(dir);
}
