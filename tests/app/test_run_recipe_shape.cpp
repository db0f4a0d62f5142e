// A run recipe's [shape] (app/run_recipe.cpp) is the pack recipe's [materials.shape], read by the
// DEM's own table: the pack recipe `run` writes gives the granules that shape (the walls stay
// steel spheres' material), leaves out the embedding of fines, and its bad values and
// combinations are refused naming the key, the value and what is allowed.
#include "run_recipe.hpp"

#include "sinterbed/dem/recipe.hpp"

#include <gtest/gtest.h>

using namespace sinterbed;

namespace {

std::string runRecipe(const std::string& shape, const std::string& dem = "")
{
    return "[granulation]\nblend = \"base_case\"\nmaterial = \"base_case_sinter\"\ncut_mm = 1.0\n"
           "[pot]\ndiameter_mm = 50.0\nbed_height_mm = 60.0\n[dem]\nyoung_modulus_pa = 1e7\n" + dem +
           "\n[shape]\n" + shape + "\n";
}

std::string refusal(const std::string& text)
{
    try {
        app::parseRunRecipe(text, "shaped.toml");
    } catch (const std::exception& e) {
        return e.what();
    }
    return "(accepted)";
}

} // namespace

TEST(RunRecipeShape, TheWrittenPackRecipeGivesTheGranulesTheRecipesShape)
{
    const app::RunRecipe r = app::parseRunRecipe(
        runRecipe("kind = \"polyhedron\"\ncorners = 9\nelongation = 0.7\nflatness = 0.6\nrounding = 0.25\nseed = 4"),
        "shaped.toml");
    const std::string text = packRecipeToml(r, app::prepareGranules(r));
    const dem::Recipe pack = dem::parseRecipe(text, "pack_recipe.toml");
    ASSERT_TRUE(pack.shaped());
    const dem::ShapeSpec& s = pack.shapes[pack.particleMaterial];
    EXPECT_EQ(s.kind, dem::ShapeKind::Polyhedron);
    EXPECT_EQ(s.corners, 9);
    EXPECT_EQ(s.elongation, 0.7);
    EXPECT_EQ(s.flatness, 0.6);
    EXPECT_EQ(s.rounding, 0.25);
    EXPECT_EQ(s.seed, 4u);
    EXPECT_EQ(pack.shapes[pack.wallMaterial].kind, dem::ShapeKind::Sphere);
    EXPECT_FALSE(pack.embedding.enabled) << "embedding merges spheres only";
    // a sphere run recipe embeds its fines by default
    const app::RunRecipe spheres = app::parseRunRecipe(runRecipe("kind = \"sphere\""), "spheres.toml");
    EXPECT_TRUE(dem::parseRecipe(packRecipeToml(spheres, app::prepareGranules(spheres)), "p.toml").embedding.enabled);
}

TEST(RunRecipeShape, EveryKindRoundTripsThroughThePackRecipe)
{
    for (const std::string shape : {"kind = \"platonic\"\nsolid = \"octahedron\"\nrounding = 0.3",
                                    "kind = \"polygon\"\ncorners = 5\nthickness = 0.4",
                                    "kind = \"vertices\"\nvertices = [[0, 0, 0], [1, 0, 0], [0, 1, 0], [0, 0, 1.5]]"}) {
        const app::RunRecipe r = app::parseRunRecipe(runRecipe(shape), "shaped.toml");
        const dem::Recipe pack = dem::parseRecipe(packRecipeToml(r, app::prepareGranules(r)), "p.toml");
        const dem::ShapeSpec& s = pack.shapes[pack.particleMaterial];
        EXPECT_EQ(s.kind, r.shape.kind) << shape;
        EXPECT_EQ(s.rounding, r.shape.rounding) << shape;
        EXPECT_EQ(s.platonic, r.shape.platonic) << shape;
        EXPECT_EQ(s.corners, r.shape.corners) << shape;
        EXPECT_EQ(s.thickness, r.shape.thickness) << shape;
        EXPECT_EQ(s.points, r.shape.points) << shape;
    }
}

TEST(RunRecipeShape, BadShapesAndCombinationsAreRefusedNamingTheKey)
{
    EXPECT_NE(refusal(runRecipe("kind = \"polyhedron\"\ncorners = 2")).find("shaped.toml: shape.corners = 2"),
              std::string::npos)
        << refusal(runRecipe("kind = \"polyhedron\"\ncorners = 2"));
    EXPECT_NE(refusal(runRecipe("kind = \"cube\"")).find("shape.kind = \"cube\": allowed"), std::string::npos);
    EXPECT_NE(refusal(runRecipe("kind = \"platonic\"\nsolid = \"cube\"\ncolour = 3")).find("unknown key shape.colour"),
              std::string::npos);
    EXPECT_NE(refusal(runRecipe("kind = \"platonic\"\nsolid = \"cube\"", "embed_fines = true"))
                  .find("dem.embed_fines = true: allowed false with shape.kind = \"platonic\""),
              std::string::npos);
    EXPECT_NE(refusal(runRecipe("kind = \"platonic\"\nsolid = \"cube\"", "engine = \"lammps\""))
                  .find("dem.engine = \"lammps\": allowed \"sinterbed\""),
              std::string::npos);
    const std::string flow = runRecipe("kind = \"platonic\"\nsolid = \"cube\"") + "[flow]\nsphericity = 0.8\n";
    EXPECT_NE(refusal(flow).find("flow.sphericity = 0.8: allowed absent"), std::string::npos) << refusal(flow);
}
