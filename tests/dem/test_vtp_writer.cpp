// The particle VTP files read back, through a reader of the VTK format of their
// own (vtp_test_reader.hpp), as the arrays they were written from.
#include "dem_test_support.hpp"
#include "vtp_test_reader.hpp"
#include "sinterbed/dem/io/vtp_writer.hpp"
#include "sinterbed/dem/shape/rounded_shapes.hpp"

#include <gtest/gtest.h>

#include <filesystem>

using namespace sinterbed::dem;
using sinterbed::dem::testing::readVtp;
using sinterbed::dem::testing::VtpFile;

namespace {

std::filesystem::path freshDir(const std::string& name)
{
    const auto d = std::filesystem::temp_directory_path() / ("sinterbed_vtp_" + name);
    std::filesystem::remove_all(d);
    std::filesystem::create_directories(d);
    return d;
}

} // namespace

TEST(VtpWriter, GenericFileHoldsThePositionsRadiiDiametersAndExtraArrays)
{
    const auto dir = freshDir("generic");
    const std::vector<std::array<double, 3>> x = {{0.001, -0.002, 0.003}, {1.0 / 3, 2e-7, -5.5}, {0, 0, 1e300}};
    const std::vector<double> r = {0.0005, 1.0 / 7, 2.5e-3};
    const VtpPointArray drag{"drag_force", 3, {1, 2, 3, 4, 5, 6, -7, -8, -9}};
    const VtpPointArray slip{"slip_speed", 1, {0.1, 0.2, 0.3}};
    const std::string path = (dir / "p.vtp").string();
    writeParticleVtp(path, x, r, {drag, slip});

    const VtpFile f = readVtp(path);
    EXPECT_EQ(f.file.at("type"), "PolyData");
    EXPECT_EQ(f.file.at("byte_order"), "LittleEndian");
    EXPECT_EQ(f.file.at("header_type"), "UInt64");
    EXPECT_EQ(f.appended.at("encoding"), "raw");
    EXPECT_EQ(f.piece.at("NumberOfPoints"), "3");
    EXPECT_EQ(f.piece.at("NumberOfVerts"), "3");

    EXPECT_EQ(f.points.type, "Float64");
    ASSERT_EQ(f.points.components, 3);
    ASSERT_EQ(f.points.values.size(), 9u);
    for (std::size_t i = 0; i < 3; ++i)
        for (int k = 0; k < 3; ++k) EXPECT_EQ(f.points.values[3 * i + k], x[i][k]) << i << " " << k;

    const auto* radius = f.find("radius");
    const auto* diameter = f.find("diameter");
    ASSERT_TRUE(radius && diameter);
    ASSERT_EQ(radius->values.size(), 3u);
    ASSERT_EQ(diameter->values.size(), 3u);
    for (std::size_t i = 0; i < 3; ++i) {
        EXPECT_EQ(radius->values[i], r[i]);
        EXPECT_EQ(diameter->values[i], 2 * r[i]);
    }
    const auto* d = f.find("drag_force");
    const auto* s = f.find("slip_speed");
    ASSERT_TRUE(d && s);
    EXPECT_EQ(d->components, 3);
    EXPECT_EQ(d->values, drag.values);
    EXPECT_EQ(s->components, 1);
    EXPECT_EQ(s->values, slip.values);

    // one vertex cell per point, so ParaView draws every particle
    EXPECT_EQ(f.connectivity.values, (std::vector<double>{0, 1, 2}));
    EXPECT_EQ(f.offsets.values, (std::vector<double>{1, 2, 3}));
    EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
    std::filesystem::remove_all(dir);
}

TEST(VtpWriter, EmptyParticleSetIsAValidFile)
{
    const auto dir = freshDir("empty");
    const std::string path = (dir / "none.vtp").string();
    writeParticleVtp(path, {}, {}, {});
    const VtpFile f = readVtp(path);
    EXPECT_EQ(f.piece.at("NumberOfPoints"), "0");
    EXPECT_TRUE(f.points.values.empty());
    std::filesystem::remove_all(dir);
}

TEST(VtpWriter, DemSystemFileHoldsEveryParticleField)
{
    DemSystem sys;
    sys.p.add(7, 0, 0.002, 1e-4, 1e-10, Vec3(0.01, 0.02, 0.03), Vec3(0.1, -0.2, 0.3));
    sys.p.add(3, 2, 0.0015, 1e-4, 1e-10, Vec3(-0.01, 0.0, 0.05), Vec3(0, 0, -1));
    sys.p.w[0] = Vec3(10, 20, 30);
    sys.p.w[1] = Vec3(-1, -2, -3);
    const auto dir = freshDir("system");
    const std::string path = (dir / "bed.vtp").string();
    writeParticleVtp(path, sys);
    const VtpFile f = readVtp(path);
    ASSERT_EQ(f.points.values.size(), 6u);
    for (std::size_t i = 0; i < 2; ++i)
        for (int k = 0; k < 3; ++k) {
            EXPECT_EQ(f.points.values[3 * i + k], sys.p.x[i][k]);
            EXPECT_EQ(f.find("velocity")->values[3 * i + k], sys.p.v[i][k]);
            EXPECT_EQ(f.find("angular_velocity")->values[3 * i + k], sys.p.w[i][k]);
        }
    EXPECT_EQ(f.find("radius")->values, (std::vector<double>{0.002, 0.0015}));
    EXPECT_EQ(f.find("diameter")->values, (std::vector<double>{0.004, 0.003}));
    EXPECT_EQ(f.find("material")->values, (std::vector<double>{0, 2}));
    EXPECT_EQ(f.find("material")->type, "UInt16");
    EXPECT_EQ(f.find("id")->values, (std::vector<double>{7, 3}));
    EXPECT_EQ(f.find("id")->type, "UInt32");
    std::filesystem::remove_all(dir);
}

TEST(VtpWriter, MismatchedArrayIsRefusedNamingThePathAndArray)
{
    const auto dir = freshDir("mismatch");
    const std::string path = (dir / "bad.vtp").string();
    const std::vector<std::array<double, 3>> x = {{0, 0, 0}, {1, 1, 1}};
    try {
        writeParticleVtp(path, x, {0.1, 0.1}, {VtpPointArray{"drag_force", 3, {1, 2, 3}}});
        FAIL() << "accepted 3 values for 2 points of 3 components";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
        EXPECT_NE(std::string(e.what()).find("drag_force"), std::string::npos) << e.what();
    }
    EXPECT_THROW(writeParticleVtp(path, x, {0.1}, {}), std::runtime_error);
    EXPECT_FALSE(std::filesystem::exists(path));
    std::filesystem::remove_all(dir);
}

TEST(VtpWriter, UnwritableFolderIsReportedNamingThePath)
{
    const std::string path = "/nonexistent-sinterbed-folder/sub/p.vtp";
    try {
        writeParticleVtp(path, {{0, 0, 0}}, {0.1}, {});
        FAIL() << "wrote into a folder that does not exist";
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find(path), std::string::npos) << e.what();
    }
}

TEST(VtpWriter, GranuleSurfacesLieOnTheTurnedBodies)
{
    DemSystem sys;
    sys.materials = {Material{"ore"}};
    const RoundedSolid solid = makeRoundedSolid(platonicShape("cube", 0.2));
    sys.shape = std::make_unique<RoundedShapes>(std::vector<RoundedSolid>{solid});
    sys.addParticle(0, 0.002, Vec3(0.01, 0, 0.02));
    sys.addParticle(0, 0.003, Vec3(-0.01, 0.005, 0.03));
    sys.p.orientation[1] = Eigen::Quaterniond(Eigen::AngleAxisd(0.6, Vec3(1, -1, 2).normalized()));
    const auto dir = freshDir("surfaces");
    const std::string path = (dir / "bed_surfaces.vtp").string();
    writeGranuleSurfacesVtp(path, sys, 2);
    const VtpFile f = readVtp(path);
    const std::size_t perGranule = 162, triangles = 320;
    ASSERT_EQ(f.points.values.size(), 3 * 2 * perGranule);
    ASSERT_EQ(f.connectivity.values.size(), 3 * 2 * triangles);
    EXPECT_EQ(f.offsets.values.back(), 3.0 * 2 * triangles);
    EXPECT_EQ(f.piece.at("NumberOfPolys"), std::to_string(2 * triangles));
    EXPECT_EQ(f.find("id")->values[perGranule], double(sys.p.id[1]));
    const ConvexCore point{{Vec3::Zero()}};
    auto vertex = [&](std::size_t k) {
        return Vec3(f.points.values[3 * k], f.points.values[3 * k + 1], f.points.values[3 * k + 2]);
    };
    for (std::size_t i = 0; i < 2; ++i) {
        Placement body;
        body.position = sys.p.x[i];
        body.orientation = sys.p.orientation[i];
        body.scale = sys.p.scale[i];
        for (std::size_t k = i * perGranule; k < (i + 1) * perGranule; ++k) {
            Placement at;
            at.position = vertex(k);
            const CoreDistance d = coreDistance(solid.core, body, point, at);
            // on the surface, to single precision
            EXPECT_NEAR(d.distance, solid.rounding * sys.p.scale[i], 1e-6 * sys.p.scale[i]) << i << " " << k;
        }
        // the granule's mesh encloses nearly its volume
        double v = 0;
        for (std::size_t t = i * triangles; t < (i + 1) * triangles; ++t) {
            const Vec3 a = vertex(std::size_t(f.connectivity.values[3 * t]));
            const Vec3 b = vertex(std::size_t(f.connectivity.values[3 * t + 1]));
            const Vec3 c = vertex(std::size_t(f.connectivity.values[3 * t + 2]));
            v += (a - sys.p.x[i]).dot((b - sys.p.x[i]).cross(c - sys.p.x[i])) / 6;
        }
        const double exact = solid.volume * std::pow(sys.p.scale[i], 3);
        EXPECT_LT(v, exact);
        EXPECT_GT(v, 0.9 * exact);
    }
    std::filesystem::remove_all(dir);
    // a bed of spheres has no bodies to draw
    DemSystem spheres;
    spheres.p.add(1, 0, 0.002, 1e-4, 1e-10, Vec3::Zero(), Vec3::Zero());
    EXPECT_THROW(writeGranuleSurfacesVtp(path, spheres, 2), DemError);
}
