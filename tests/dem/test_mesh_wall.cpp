// Walls from STL files (MeshWall): the closest point against an exhaustive
// search, the distance against the analytic plane and cylinder walls, the
// restitution of a bounce on a two-triangle floor against the input, a pour
// onto an inclined plate that no bead passes through, and the recipe's errors.
#include "dem_test_support.hpp"
#include "sinterbed/dem/io/bed_file.hpp"
#include "sinterbed/dem/wall/mesh_wall.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <random>

using namespace sinterbed::dem;
using namespace sinterbed::dem::testing;

namespace {

std::string tempPath(const std::string& name)
{
    return (std::filesystem::temp_directory_path() / ("sinterbed_mesh_" + name)).string();
}

// A square [-h, h]^2 at height z as two triangles with normals +z.
std::vector<Triangle> square(double h, double z)
{
    const Vec3 a(-h, -h, z), b(h, -h, z), c(h, h, z), d(-h, h, z);
    return {Triangle{a, b, c}, Triangle{a, c, d}};
}

// The mantle of a vertical cylinder as n flat panels (two triangles each) with
// vertices on the circle of radius R, normals pointing to the axis.
std::vector<Triangle> cylinderMantle(double R, double z0, double z1, int n)
{
    std::vector<Triangle> t;
    for (int k = 0; k < n; ++k) {
        const double a0 = 2 * M_PI * k / n, a1 = 2 * M_PI * (k + 1) / n;
        const Vec3 p0(R * std::cos(a0), R * std::sin(a0), z0), p1(R * std::cos(a1), R * std::sin(a1), z0);
        const Vec3 q0 = p0 + Vec3(0, 0, z1 - z0), q1 = p1 + Vec3(0, 0, z1 - z0);
        t.push_back({p0, q1, p1}); // (q1 - p0) x (p1 - p0) points inwards
        t.push_back({p0, q0, q1});
    }
    return t;
}

void writeBinaryStl(const std::string& path, const std::vector<Triangle>& facets, std::size_t keepBytes = SIZE_MAX)
{
    std::string bytes(80, ' ');
    const std::uint32_t n = static_cast<std::uint32_t>(facets.size());
    bytes.append(reinterpret_cast<const char*>(&n), 4);
    for (const Triangle& t : facets) {
        const Vec3 nn = (t[1] - t[0]).cross(t[2] - t[0]).normalized();
        float v[12] = {float(nn.x()), float(nn.y()), float(nn.z())};
        for (int k = 0; k < 3; ++k)
            for (int c = 0; c < 3; ++c) v[3 + 3 * k + c] = float(t[k][c]);
        bytes.append(reinterpret_cast<const char*>(v), sizeof v);
        bytes.append(2, '\0');
    }
    std::ofstream(path, std::ios::binary).write(bytes.data(), std::min(keepBytes, bytes.size()));
}

} // namespace

TEST(MeshWall, ClosestPointOnTriangleIsTheNearestOfADenseSample)
{
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (int trial = 0; trial < 40; ++trial) {
        const Vec3 a(u(rng), u(rng), u(rng)), b(u(rng), u(rng), u(rng)), c(u(rng), u(rng), u(rng));
        const Vec3 p = 2.0 * Vec3(u(rng), u(rng), u(rng));
        const Vec3 q = closestPointOnTriangle(p, a, b, c);
        // q lies in the triangle: barycentric coordinates in [0, 1]
        const Vec3 n = (b - a).cross(c - a);
        EXPECT_NEAR((q - a).dot(n), 0.0, 1e-12 * n.norm());
        const double wb = (q - a).cross(c - a).dot(n) / n.squaredNorm(), wc = (b - a).cross(q - a).dot(n) / n.squaredNorm();
        EXPECT_GE(wb, -1e-12);
        EXPECT_GE(wc, -1e-12);
        EXPECT_LE(wb + wc, 1.0 + 1e-12);
        // no sampled point of the triangle is nearer
        const int m = 300;
        double best = 1e300;
        for (int i = 0; i <= m; ++i)
            for (int j = 0; i + j <= m; ++j) best = std::min(best, (a + (b - a) * (double(i) / m) + (c - a) * (double(j) / m) - p).norm());
        const double spacing = std::max({(b - a).norm(), (c - a).norm()}) / m;
        EXPECT_LE((q - p).norm(), best + 1e-12);
        EXPECT_GE((q - p).norm(), best - spacing);
    }
}

TEST(MeshWall, FlatSquareGivesThePlaneWallsDistanceAndNormal)
{
    const PlaneWall plane(0, Vec3::Zero(), Vec3::UnitZ());
    const MeshWall oneSided(0, square(1.0, 0.0), MeshWall::Sides::NormalSide);
    const MeshWall twoSided(0, square(1.0, 0.0), MeshWall::Sides::Both);
    for (const Vec3& p : {Vec3(0.3, -0.4, 0.01), Vec3(-0.9, 0.2, 0.5), Vec3(0.1, 0.1, -0.02)}) {
        Vec3 nPlane, nOne, nTwo;
        const double dPlane = plane.distance(p, nPlane);
        EXPECT_NEAR(oneSided.distance(p, nOne), dPlane, 1e-16) << p.transpose();
        EXPECT_TRUE(nOne.isApprox(nPlane, 1e-13)) << nOne.transpose();
        // both sides: unsigned, and the normal points from the particle to the plate
        EXPECT_NEAR(twoSided.distance(p, nTwo), std::abs(dPlane), 1e-16);
        EXPECT_TRUE(nTwo.isApprox(p.z() > 0 ? nPlane : Vec3(-nPlane), 1e-13)) << nTwo.transpose();
    }
    // beyond an edge the nearest point is on the edge
    Vec3 n;
    EXPECT_NEAR(twoSided.distance(Vec3(1.3, 0.0, 0.4), n), 0.5, 1e-14);
    EXPECT_TRUE(n.isApprox(Vec3(-0.6, 0.0, -0.8), 1e-14));
}

TEST(MeshWall, TessellatedCylinderIsWithinItsSagittaOfTheCylinderWall)
{
    const double R = 0.035;
    const int panels = 180;
    const CylinderWall cyl(0, 0, 0, R);
    const MeshWall mesh(0, cylinderMantle(R, -0.01, 0.21, panels), MeshWall::Sides::NormalSide);
    const double sagitta = R * (1 - std::cos(M_PI / panels));
    std::mt19937_64 rng(3);
    std::uniform_real_distribution<double> rho(0.0, 0.999 * R), phi(0, 2 * M_PI), z(0.0, 0.2);
    for (int k = 0; k < 2000; ++k) {
        const double r = rho(rng), a = phi(rng);
        const Vec3 p(r * std::cos(a), r * std::sin(a), z(rng));
        Vec3 nc, nm;
        const double dc = cyl.distance(p, nc), dm = mesh.distance(p, nm);
        ASSERT_LE(dm, dc + 1e-12);            // the panels lie inside the circle
        ASSERT_GE(dm, dc - sagitta - 1e-12);  // by at most the sagitta
        ASSERT_GT(nm.dot(nc), std::cos(M_PI / panels) - 1e-9);
    }
    // a point past the panels (outside the pot) has a negative distance on the normal side
    Vec3 n;
    EXPECT_LT(mesh.distance(Vec3(1.01 * R, 0, 0.1), n), 0.0);
}

TEST(MeshWall, AsciiAndBinaryStlFilesReadTheSameFacets)
{
    const auto facets = cylinderMantle(0.02, 0.0, 0.05, 12);
    const std::string ascii = tempPath("ascii.stl"), binary = tempPath("binary.stl");
    writeStlAscii(ascii, facets);
    writeBinaryStl(binary, facets);
    const StlMesh a = readStl(ascii, 1.0), b = readStl(binary, 1.0);
    ASSERT_EQ(a.facets.size(), facets.size());
    ASSERT_EQ(b.facets.size(), facets.size());
    for (std::size_t f = 0; f < facets.size(); ++f)
        for (int k = 0; k < 3; ++k) {
            EXPECT_TRUE(a.facets[f][k].isApprox(facets[f][k], 1e-15));
            EXPECT_LT((b.facets[f][k] - facets[f][k]).norm(), 1e-8); // binary STL holds floats
        }
    // scale: a file in mm
    const StlMesh mm = readStl(ascii, 1e-3);
    EXPECT_NEAR(mm.facets[0][1].norm(), 1e-3 * facets[0][1].norm(), 1e-18);
}

TEST(MeshWall, ZeroAreaFacetsAreDroppedAndCounted)
{
    auto facets = square(0.01, 0.0);
    facets.push_back({Vec3(0, 0, 0), Vec3(1e-3, 0, 0), Vec3(2e-3, 0, 0)}); // collinear
    const std::string path = tempPath("degenerate.stl");
    writeStlAscii(path, facets);
    const StlMesh m = readStl(path, 1.0);
    EXPECT_EQ(m.facets.size(), 2u);
    EXPECT_EQ(m.degenerateDropped, 1u);
}

TEST(MeshWall, BadFilesAreRefusedWithAMessage)
{
    auto refused = [](const std::string& path, const std::string& phrase) {
        try {
            readStl(path, 1.0);
            ADD_FAILURE() << path << " was accepted";
        } catch (const DemError& e) {
            EXPECT_NE(std::string(e.what()).find(phrase), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        }
    };
    refused(tempPath("does_not_exist.stl"), "cannot be opened");
    const std::string empty = tempPath("empty.stl");
    std::ofstream(empty).close();
    refused(empty, "no facet");
    const std::string truncated = tempPath("truncated.stl");
    writeBinaryStl(truncated, square(0.01, 0.0), 84 + 50 + 20); // the second facet cut short
    refused(truncated, "not a readable");
    const std::string text = tempPath("text.stl");
    std::ofstream(text) << "solid x\n  facet normal 0 0 1\n    outer loop\n      vertex 0 0 0\n      vertex nonsense\n";
    refused(text, "not a readable");
}

// A bead dropped on a two-triangle floor rebounds with the input restitution,
// as on the analytic plane (tests/dem/test_collision.cpp).
TEST(MeshWall, RestitutionOnATriangleFloorEqualsInput)
{
    for (const char* law : {"hertz", "linear"}) {
        double rebound[2];
        for (int useMesh = 0; useMesh < 2; ++useMesh) {
            PairSetup s;
            s.normal = law;
            s.e = 0.77;
            auto sys = makeSystem(s);
            const double r = 1.5e-3, v = 1.0;
            if (useMesh) sys->walls.push_back(std::make_unique<MeshWall>(0, square(0.05, 0.0), MeshWall::Sides::NormalSide));
            else sys->walls.push_back(std::make_unique<PlaneWall>(0, Vec3::Zero(), Vec3::UnitZ()));
            sys->dt = 2e-7;
            sys->skin = 0.2 * r;
            sys->domainLo = Vec3::Constant(-0.1);
            sys->domainHi = Vec3::Constant(0.1);
            // off the diagonal that splits the square, so one facet carries the contact
            sys->addParticle(0, r, Vec3(0.01, -0.004, r + 1e-5), Vec3(0, 0, -v));
            for (int k = 0; k < 200000 && !(sys->p.v[0].z() > 0 && sys->p.x[0].z() > r + 1e-6); ++k) sys->step();
            rebound[useMesh] = sys->p.v[0].z() / v;
        }
        EXPECT_NEAR(rebound[1], 0.77, 0.0077) << law;
        EXPECT_NEAR(rebound[1], rebound[0], 1e-9) << law;
    }
}

// Beads poured in the pot onto a plate inclined at 20 degrees that spans the
// pot's cross-section (both sides active): a layer of beads rests on it, none
// passes through it, and the overlaps with it stay as small as those with the
// analytic walls.
TEST(MeshWall, PourOntoAnInclinedPlateInThePot)
{
    const double tilt = 20.0 * M_PI / 180.0, zc = 0.02, h = 0.02;
    const Vec3 ex(std::cos(tilt), 0, std::sin(tilt)), ey(0, 1, 0), c(0, 0, zc);
    const std::vector<Triangle> plate = {Triangle{c - h * ex - h * ey, c + h * ex - h * ey, c + h * ex + h * ey},
                                         Triangle{c - h * ex - h * ey, c + h * ex + h * ey, c - h * ex + h * ey}};
    const std::string path = tempPath("plate_mm.stl");
    std::vector<Triangle> mm = plate;
    for (auto& t : mm)
        for (auto& v : t) v *= 1e3; // written in mm, read with scale = 1e-3
    writeStlAscii(path, mm);
    const std::string recipe = std::string(R"(
seed = 5
[[materials]]
name = "glass"
density = 2500
youngs_modulus = 1e7
poisson_ratio = 0.25
[[materials]]
name = "steel"
density = 7800
youngs_modulus = 2e7
poisson_ratio = 0.3
[[interactions]]
materials = ["glass", "glass"]
restitution = 0.77
friction = 0.39
[[interactions]]
materials = ["glass", "steel"]
pairs = "particle-wall"
restitution = 0.6
friction = 0.5
[pot]
diameter = 0.03
height = 0.07
[particles]
material = "glass"
diameter = 0.003
[[walls]]
file = ")") + path + R"("
material = "steel"
scale = 1e-3
[pour]
zone_bottom = 0.045
mass_rate = 0.3
batch_interval = 0.01
target_count = 150
[settle]
min_time = 0.15
max_time = 0.15
)";
    RecipePour run(recipe.c_str());
    ASSERT_EQ(run.sys.walls.size(), 3u);
    EXPECT_EQ(run.sys.walls[2]->kind(), "mesh");
    EXPECT_EQ(run.sys.walls[2]->material(), 1);
    ASSERT_TRUE(run.pour->run());
    ASSERT_EQ(run.sys.p.size(), 150u);
    const double r = 0.0015;
    int onPlate = 0;
    double deepest = 0, lowest = 1;
    const Vec3 normal = ex.cross(ey); // upwards
    ASSERT_GT(normal.z(), 0.9);
    for (std::size_t i = 0; i < run.sys.p.size(); ++i) {
        Vec3 n;
        const double d = run.sys.walls[2]->distance(run.sys.p.x[i], n);
        deepest = std::max(deepest, r - d);
        if (d < r) ++onPlate;
        lowest = std::min(lowest, (run.sys.p.x[i] - c).dot(normal)); // height of the centre above the plate
    }
    EXPECT_GT(onPlate, 40);
    EXPECT_GT(lowest, 0.99 * r);          // every bead is above the plate
    EXPECT_LT(deepest, 0.01 * 2 * r);     // overlap below 1 % of d, as on the pot's own walls
}

// One glass material in a 30 x 60 mm pot of 3 mm beads, with the given walls
// and pour / settle tables.
static std::string smallPotRecipe(const std::string& walls, const std::string& pourAndSettle)
{
    return R"(
seed = 2
[[materials]]
name = "glass"
density = 2500
youngs_modulus = 1e7
[[interactions]]
materials = ["glass", "glass"]
restitution = 0.77
friction = 0.39
[pot]
diameter = 0.03
height = 0.06
[particles]
diameter = 0.003
)" + walls + pourAndSettle;
}

class MeshWallRecipe : public ::testing::Test {
protected:
    std::string base(const std::string& walls) { return smallPotRecipe(walls, "[pour]\nmass_rate = 0.3\ntarget_count = 10\n"); }
    void refused(const std::string& walls, const std::string& field, const std::string& phrase)
    {
        try {
            parseRecipe(base(walls));
            ADD_FAILURE() << "accepted: " << walls;
        } catch (const RecipeError& e) {
            EXPECT_NE(std::string(e.what()).find(field), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find(phrase), std::string::npos) << e.what();
        }
    }
};

TEST_F(MeshWallRecipe, FieldsAreValidated)
{
    const std::string plate = tempPath("recipe_plate.stl");
    writeStlAscii(plate, square(0.01, 0.02));
    const Recipe ok = parseRecipe(base("[[walls]]\nfile = \"" + plate + "\"\nsides = \"normal-side\"\n"));
    ASSERT_EQ(ok.meshWalls.size(), 1u);
    EXPECT_EQ(ok.meshWalls[0].sides, MeshWall::Sides::NormalSide);
    EXPECT_EQ(ok.meshWalls[0].mesh->facets.size(), 2u);
    refused("[[walls]]\nmaterial = \"glass\"\n", "walls[0].file", "missing");
    refused("[[walls]]\nfile = \"" + tempPath("nowhere.stl") + "\"\n", "walls[0].file", "cannot be opened");
    refused("[[walls]]\nfile = \"" + plate + "\"\nscale = 0\n", "walls[0].scale", "allowed [1e-09, 1000]");
    refused("[[walls]]\nfile = \"" + plate + "\"\nsides = \"inside\"\n", "walls[0].sides", "\"both\", \"normal-side\"");
    refused("[[walls]]\nfile = \"" + plate + "\"\nmaterial = \"steel\"\n", "walls[0].material", "glass");
    refused("[[walls]]\nfile = \"" + plate + "\"\ncolour = 1\n", "walls[0].colour", "unknown key");
    // the plate lies in the pot in metres; read as mm-in-metres (x 1000) it does not
    refused("[[walls]]\nfile = \"" + plate + "\"\nscale = 1000\n", "walls[0].file", "no facet lies inside the pot");
}

// A checkpoint records its walls: continuing it after the STL file has been
// edited (same recipe text, one vertex moved) is refused; with the same file
// it continues on the trajectory of a run that never stopped.
TEST(MeshWall, CheckpointIsNotContinuedAgainstAnEditedStlFile)
{
    const std::string stl = tempPath("checkpoint_floor.stl"), ckpt = tempPath("checkpoint_mesh.h5");
    auto floor = square(0.02, 0.005);
    writeStlAscii(stl, floor);
    const std::string recipe = smallPotRecipe("[[walls]]\nfile = \"" + stl + "\"\n",
                                              "[pour]\nzone_bottom = 0.03\nmass_rate = 0.3\nbatch_interval = 0.01\n"
                                              "target_count = 60\n[settle]\nmin_time = 0.05\nmax_time = 0.05\n");
    RecipePour whole(recipe.c_str());
    ASSERT_TRUE(whole.pour->run());
    RecipePour first(recipe.c_str());
    first.pour->run(nullptr, {}, 0.5, 2500);
    writeCheckpoint(ckpt, first.sys, first.pour->state(), RunMetadata{first.recipe.text});
    {
        RecipePour resumed(recipe.c_str());
        readCheckpoint(ckpt, resumed.sys, resumed.pour->state(), resumed.recipe.text);
        ASSERT_TRUE(resumed.pour->run());
        EXPECT_EQ(trajectoryState(resumed.sys), trajectoryState(whole.sys));
        // every bead rests on the STL floor at z = 5 mm, none below it
        for (const Vec3& x : resumed.sys.p.x) EXPECT_GT(x.z(), 0.005 + 0.99 * 0.0015);
    }
    floor[0][0].z() += 1e-4; // the file is edited between the two runs
    writeStlAscii(stl, floor);
    RecipePour edited(recipe.c_str());
    try {
        readCheckpoint(ckpt, edited.sys, edited.pour->state(), edited.recipe.text);
        ADD_FAILURE() << "a checkpoint was continued against an edited STL file";
    } catch (const DemError& e) {
        EXPECT_NE(std::string(e.what()).find("other walls"), std::string::npos) << e.what();
    }
    std::filesystem::remove(ckpt);
}
