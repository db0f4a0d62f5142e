// A run recipe's adhesion (app/run_recipe.cpp): a material that declares its moisture becomes
// capillary bridges between granules and against the pot's wall and grid, with the free water
// on the granules, when the recipe or the material asks for it; the force fraction stays
// available; and the mismatches are refused naming the key, the value and what is allowed.
// The pack recipe the run recipe writes is read back by the DEM's own parser.
#include "run_recipe.hpp"

#include "sinterbed/dem/recipe.hpp"

#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

using namespace sinterbed;

namespace {

constexpr double kFreeWater = 0.1 * 0.055 * 2000.0 / 997.0; // base case: 10 % of 5.5 % of a 2000 kg/m3 granule

std::string runRecipe(const std::string& dem, const std::string& material = "base_case_sinter",
                      const std::string& granulation = "")
{
    return "[granulation]\nblend = \"base_case\"\nmaterial = \"" + material + "\"\ncut_mm = 1.0\n" + granulation +
           "\n[pot]\ndiameter_mm = 50.0\nbed_height_mm = 60.0\n[dem]\n" + dem + "\n";
}

dem::Recipe packOf(const std::string& text)
{
    const app::RunRecipe r = app::parseRunRecipe(text, "wet.toml");
    const std::string pack = packRecipeToml(r, app::prepareGranules(r));
    return dem::parseRecipe(pack, "pack_recipe.toml");
}

std::string refusal(const std::string& text)
{
    try {
        packOf(text);
    } catch (const std::exception& e) {
        return e.what();
    }
    return "(accepted)";
}

// A material file beside the test's temporary folder (per process: CTest runs tests side by side).
std::string materialFile(const std::string& name, const std::string& moistureAndAdhesion)
{
    const auto dir = std::filesystem::temp_directory_path() / ("sinterbed_moist_" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    const auto path = dir / (name + ".toml");
    std::ofstream(path) << "[material]\nname = \"" << name
                        << "\"\ndensity_kg_m3 = 2000\nyoung_modulus_pa = 1.05e5\npoisson_ratio = 0.25\n"
                           "static_friction = 1.0\nrolling_resistance = 0.15\nrestitution = 0.1\n"
                        << moistureAndAdhesion;
    return path.string();
}

void expectCapillary(const dem::Recipe& pack, double sigma, double freeWater)
{
    ASSERT_EQ(pack.materials[0].name, "base_case_sinter");
    EXPECT_NEAR(pack.materials[0].liquidFraction, freeWater, 1e-9 * freeWater);
    EXPECT_EQ(pack.materials[0].liquidSplit, dem::LiquidSplit::Surface);
    ASSERT_EQ(pack.interactions.size(), 2u);
    for (const auto& it : pack.interactions) {
        EXPECT_EQ(it.spec.adhesion.name, "capillary");
        EXPECT_NEAR(it.spec.adhesion.params.value("surface_tension"), sigma, 1e-12 * sigma);
        EXPECT_EQ(it.spec.adhesion.params.value("contact_angle"), 0.0);
        EXPECT_EQ(it.spec.adhesion.params.value("bridge_fraction"), 0.1);
    }
    EXPECT_EQ(pack.interactions[0].spec.kind, dem::PairKind::ParticleParticle);
    EXPECT_EQ(pack.interactions[1].spec.kind, dem::PairKind::ParticleWall); // the steel wall and grid
    // contacts held by bridges need half the force-fraction runs' share of the contact time
    EXPECT_EQ(pack.safetyRayleigh, 0.075);
    EXPECT_EQ(pack.safetyContact, 0.075);
}

} // namespace

TEST(RunRecipeMoisture, BaseCaseKeepsTheStudysForceFractionUnlessTheRecipeAsksForCapillaryBridges)
{
    const dem::Recipe ff = packOf(runRecipe(""));
    EXPECT_EQ(ff.interactions[0].spec.adhesion.name, "force-fraction");
    EXPECT_EQ(ff.interactions[1].spec.adhesion.name, "force-fraction");
    EXPECT_EQ(ff.materials[0].liquidFraction, 0.0);
    EXPECT_EQ(ff.safetyRayleigh, 0.15);
    const dem::Recipe explicitFf = packOf(runRecipe("adhesion = \"force-fraction\"\nforce_fraction = 0.2"));
    EXPECT_EQ(explicitFf.interactions[0].spec.adhesion.params.value("force_fraction"), 0.2);
    expectCapillary(packOf(runRecipe("adhesion = \"capillary\"")), 0.072, kFreeWater);
}

TEST(RunRecipeMoisture, AMaterialThatDeclaresMoistureAndNoLawBondsByWaterBridges)
{
    const std::string wet = materialFile("base_case_sinter", "moisture_percent = 5.5\nfree_water_fraction = 0.1\n");
    expectCapillary(packOf(runRecipe("", wet)), 0.072, kFreeWater);
    // the force fraction stays one key away, with its values given
    const dem::Recipe ff = packOf(runRecipe("adhesion = \"force-fraction\"\nforce_fraction = 0.1\nadhesion_range_mm = 0.1", wet));
    EXPECT_EQ(ff.interactions[0].spec.adhesion.name, "force-fraction");
    EXPECT_EQ(ff.materials[0].liquidFraction, 0.0);
}

// Coarse graining (bulk stress, the default: forces x alpha^2): sigma x alpha, the free water the
// same share of the volume (so the surface split's film, that share x d32/6, grows as alpha).
TEST(RunRecipeMoisture, CoarseGrainingScalesTheSurfaceTensionAndKeepsTheFreeWaterShare)
{
    const dem::Recipe fine = packOf(runRecipe("adhesion = \"capillary\""));
    const dem::Recipe coarse = packOf(runRecipe("adhesion = \"capillary\"", "base_case_sinter", "coarse_graining = 2.0"));
    expectCapillary(coarse, 2 * 0.072, kFreeWater);
    EXPECT_NEAR(coarse.materials[0].liquidFilm / fine.materials[0].liquidFilm, 2.0, 1e-9);
}

TEST(RunRecipeMoisture, MismatchesAreRefusedNamingTheKeyTheValueAndWhatIsAllowed)
{
    struct Case {
        std::string text;
        std::vector<std::string> needles;
    };
    const std::string tooWet = materialFile("too_wet", "moisture_percent = 40\nfree_water_fraction = 1.0\n");
    const std::string fixedBridge = materialFile(
        "fixed_bridge", "[adhesion]\nlaw = \"capillary_bridge\"\nsurface_tension_n_m = 0.072\nbridge_volume_mm3 = 1\n"
                        "contact_angle_deg = 0\n");
    const std::string wet = materialFile("wet", "moisture_percent = 5.5\nfree_water_fraction = 0.1\n");
    const Case cases[] = {
        {runRecipe("adhesion = \"glue\""), {"dem.adhesion = \"glue\"", "allowed", "\"capillary\"", "\"force-fraction\""}},
        {runRecipe("adhesion = \"capillary\"", "glass_beads_3mm"), {"dem.adhesion = \"capillary\"", "glass_beads_3mm",
                                                                   "declares no moisture", "moisture_percent"}},
        {runRecipe("adhesion = \"capillary\"\nforce_fraction = 0.1"), {"dem.force_fraction", "dem.adhesion = \"capillary\""}},
        {runRecipe("adhesion = \"force-fraction\"", wet), {"dem.adhesion = \"force-fraction\"", "capillary_bridge",
                                                          "dem.force_fraction", "dem.adhesion_range_mm"}},
        {runRecipe("", tooWet), {"moisture_percent = 40", "free_water_fraction = 1", "at most 0.5"}},
        {runRecipe("", fixedBridge), {"fixed_bridge", "fixed volume", "moisture_percent"}},
    };
    for (const Case& c : cases) {
        const std::string message = refusal(c.text);
        for (const auto& n : c.needles) EXPECT_NE(message.find(n), std::string::npos) << n << " not in: " << message;
    }
}

// A material of the upscaling study's linear cohesion: the granules' pull-off force and
// distance as the file gives them, and against the steel walls the study's own particle-wall
// values, F0_pw = 2 F0 and D0_pw = 0.8 D0.
TEST(RunRecipeAdhesion, LinearCohesionTakesTheStudysWallValues)
{
    const std::string path = materialFile(
        "cohesive", "[adhesion]\nlaw = \"linear_cohesion\"\npull_off_force_n = 0.0095\npull_off_distance_mm = 1.4\n");
    const dem::Recipe pack = packOf(runRecipe("", path));
    ASSERT_EQ(pack.interactions.size(), 2u);
    const auto& pp = pack.interactions[0].spec.adhesion, &pw = pack.interactions[1].spec.adhesion;
    EXPECT_EQ(pp.name, "linear-cohesion");
    EXPECT_DOUBLE_EQ(pp.params.value("pull_off_force"), 0.0095);
    EXPECT_DOUBLE_EQ(pp.params.value("pull_off_distance"), 1.4e-3);
    EXPECT_EQ(pack.interactions[1].spec.kind, dem::PairKind::ParticleWall);
    EXPECT_DOUBLE_EQ(pw.params.value("pull_off_force"), 0.019);
    EXPECT_DOUBLE_EQ(pw.params.value("pull_off_distance"), 1.12e-3);
}
