// The bed file: what writeBedHdf5 stores, readBedFile gives back; the pot check
// refuses only particles wholly outside the pot; a write that fails leaves the
// earlier bed as it was.
#include "sinterbed/dem/bed_analysis.hpp"
#include "sinterbed/dem/io/bed_file.hpp"
#include "sinterbed/dem/io/hdf5_file.hpp"
#include "sinterbed/dem/shape/rounded_shapes.hpp"

#include <gtest/gtest.h>

#include <csignal>
#include <filesystem>
#include <random>

#include <sys/resource.h>

using namespace sinterbed::dem;

namespace {

const std::string kRecipe = "# a hand-made bed\n[pot]\ndiameter = 0.05\nheight = 0.1\n";

// N spheres of 2-3 mm radius at random places inside a 50 mm pot, two materials.
DemSystem handMadeBed(std::size_t n, unsigned seed)
{
    DemSystem sys;
    sys.materials = {Material{"ore"}, Material{"coke"}};
    std::mt19937 g(seed);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
        const double r = 0.002 + 0.001 * u(g), rho = (0.025 - r) * std::sqrt(u(g)), phi = 6.283185307 * u(g);
        sys.p.add(static_cast<std::uint32_t>(100 + i), static_cast<std::uint16_t>(i % 2), r, 1e-4, 1e-9,
                  Vec3(rho * std::cos(phi), rho * std::sin(phi), r + 0.05 * u(g)), Vec3(u(g), -u(g), 0.1 * u(g)));
    }
    return sys;
}

void writeBed(const std::string& path, const DemSystem& sys, const std::string& recipe = kRecipe)
{
    writeBedHdf5(path, sys, analyseBed(sys.p, 0, 0, 0.025, 0), ContactStats{}, RunMetadata{recipe, "hand.toml", 7});
}

std::string tmpPath(const std::string& name)
{
    return (std::filesystem::temp_directory_path() / ("sinterbed_bedfile_" + name)).string();
}

} // namespace

TEST(BedFile, ReadGivesBackWhatWasWritten)
{
    const DemSystem sys = handMadeBed(200, 1);
    const std::string path = tmpPath("roundtrip.h5");
    writeBed(path, sys);
    const StoredBed b = readBedFile(path);
    EXPECT_EQ(b.schema, "sinterbed-bed/1");
    EXPECT_EQ(b.recipeText, kRecipe);
    ASSERT_TRUE(b.potDiameter && b.potHeight);
    EXPECT_EQ(*b.potDiameter, 0.05);
    EXPECT_EQ(*b.potHeight, 0.1);
    EXPECT_EQ(b.particles.id, sys.p.id);
    EXPECT_EQ(b.particles.material, sys.p.material);
    EXPECT_EQ(b.particles.radius, sys.p.radius);
    EXPECT_EQ(b.particles.x, sys.p.x);
    EXPECT_EQ(b.particles.v, sys.p.v);
    std::filesystem::remove(path);
}

// N granules of two materials, rounded cubes and spheres, 2-3 mm equal-volume radius, turned
// at random.
DemSystem handMadeShapedBed(std::size_t n)
{
    DemSystem sys;
    sys.materials = {Material{"ore"}, Material{"coke"}};
    sys.shape = std::make_unique<RoundedShapes>(
        std::vector<RoundedSolid>{makeRoundedSolid(platonicShape("cube", 0.2)), makeRoundedSolid(ShapeSpec{})});
    std::mt19937 g(3);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    for (std::size_t i = 0; i < n; ++i) {
        const double r = 0.002 + 0.001 * u(g), rho = 0.015 * std::sqrt(u(g)), phi = 6.283185307 * u(g);
        sys.addParticle(static_cast<std::uint16_t>(i % 2), r, Vec3(rho * std::cos(phi), rho * std::sin(phi), 0.01 + 0.05 * u(g)));
        sys.p.orientation.back() = Eigen::Quaterniond(u(g) - 0.5, u(g) - 0.5, u(g) - 0.5, u(g) - 0.5).normalized();
    }
    return sys;
}

TEST(BedFile, ShapedBedKeepsItsBodiesOrientationsAndSphericities)
{
    const DemSystem sys = handMadeShapedBed(60);
    const std::string path = tmpPath("shaped.h5");
    writeBed(path, sys);
    const StoredBed b = readBedFile(path);
    const std::vector<double> rv = sys.p.equalVolumeRadii();
    EXPECT_EQ(b.particles.radius, rv);
    ASSERT_EQ(b.orientation.size(), sys.p.size());
    for (std::size_t i = 0; i < sys.p.size(); ++i)
        EXPECT_LT((b.orientation[i].coeffs() - sys.p.orientation[i].coeffs()).norm(), 1e-15) << i;
    ASSERT_EQ(b.shapes.size(), 2u);
    const RoundedSolid& cube = *sys.shape->solid(0);
    EXPECT_EQ(b.shapes[0].coreVertices, cube.core.vertices);
    EXPECT_EQ(b.shapes[0].rounding, cube.rounding);
    EXPECT_EQ(b.shapes[0].sphericity, cube.sphericity);
    EXPECT_EQ(b.shapes[1].sphericity, 1.0);
    EXPECT_EQ(b.shapes[1].rounding, 0.5);
    // the diameter and the per-granule sphericity are those of each granule's own body
    const H5File f = H5File::open(path);
    const std::vector<double> d = f.read<double>("/particles/diameter"), psi = f.read<double>("/particles/sphericity");
    for (std::size_t i = 0; i < sys.p.size(); ++i) {
        EXPECT_EQ(d[i], 2 * rv[i]);
        EXPECT_EQ(psi[i], sys.p.material[i] == 0 ? cube.sphericity : 1.0);
    }
    std::filesystem::remove(path);
}

TEST(BedFile, ShapedBedWithABadOrientationIsRefusedNamingTheParticle)
{
    DemSystem sys = handMadeShapedBed(10);
    sys.p.orientation[3] = Eigen::Quaterniond(2, 0, 0, 0);
    const std::string path = tmpPath("bad_orientation.h5");
    writeBed(path, sys);
    try {
        readBedFile(path);
        ADD_FAILURE() << "accepted an orientation of length 2";
    } catch (const DemError& e) {
        const std::string m = e.what();
        EXPECT_NE(m.find("particle 3 has orientation (2, 0, 0, 0)"), std::string::npos) << m;
        EXPECT_NE(m.find("unit quaternion"), std::string::npos) << m;
    }
    std::filesystem::remove(path);
}

// Soft contacts press a particle into the wall or the floor by part of its radius: only a
// particle wholly outside the pot is refused.
TEST(BedFile, PotCheckRefusesOnlyParticlesWhollyOutside)
{
    ParticleStore p;
    const double R = 0.025, r = 0.002;
    p.add(0, 0, r, 1, 1, Vec3(R + 0.9 * r, 0, 0.01), Vec3::Zero()); // centre beyond the wall, sphere still in
    p.add(1, 0, r, 1, 1, Vec3(0, 0, -0.9 * r), Vec3::Zero());        // centre below the floor, sphere still in
    p.add(2, 0, r, 1, 1, Vec3(0, 0, 0.1 + 0.9 * r), Vec3::Zero());   // centre above the top, sphere still in
    EXPECT_NO_THROW(checkBedFitsPot(p, 2 * R, 0.1, "bed.h5"));
    auto refused = [&](std::size_t i, const Vec3& x, const char* words) {
        ParticleStore q = p;
        q.x[i] = x;
        try {
            checkBedFitsPot(q, 2 * R, 0.1, "bed.h5");
            ADD_FAILURE() << "particle " << i << " at " << x.transpose() << " was accepted";
        } catch (const DemError& e) {
            EXPECT_NE(std::string(e.what()).find(words), std::string::npos) << e.what();
            EXPECT_NE(std::string(e.what()).find("particle " + std::to_string(i)), std::string::npos) << e.what();
        }
    };
    refused(0, Vec3(0, R + 1.1 * r, 0.01), "outside the pot");
    refused(1, Vec3(0, 0, -1.1 * r), "below the pot's floor");
    refused(2, Vec3(0, 0, 0.1 + 1.1 * r), "above the pot's top");
    p.radius[1] = R; // as wide as the pot
    EXPECT_THROW(checkBedFitsPot(p, 2 * R, std::nullopt, "bed.h5"), DemError);
}

// A file-size limit (SIGXFSZ ignored, as a full disk: write(2) fails) makes the write
// throw, naming the file and the reason, and the bed written before stays readable, whole.
TEST(BedFile, FailedWriteThrowsAndKeepsTheEarlierBed)
{
    const DemSystem first = handMadeBed(50, 2), second = handMadeBed(5000, 3);
    const std::string path = tmpPath("limited.h5");
    writeBed(path, first);
    const auto size = std::filesystem::file_size(path);
    struct rlimit old;
    getrlimit(RLIMIT_FSIZE, &old);
    const auto oldHandler = std::signal(SIGXFSZ, SIG_IGN);
    struct rlimit lim = old;
    lim.rlim_cur = 2 * size; // the bigger bed does not fit
    ASSERT_EQ(setrlimit(RLIMIT_FSIZE, &lim), 0);
    std::string message;
    try {
        writeBed(path, second);
    } catch (const DemError& e) {
        message = e.what();
    }
    setrlimit(RLIMIT_FSIZE, &old);
    std::signal(SIGXFSZ, oldHandler);
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find("File too large"), std::string::npos) << message;
    EXPECT_FALSE(std::filesystem::exists(path + ".tmp"));
    EXPECT_EQ(readBedFile(path).particles.x, first.p.x);
    std::filesystem::remove(path);
}

// A stored pot of infinite or 1e300 m would hold any bed, so the pot check would pass every
// particle: a stored [pot] size outside a pack recipe's range is refused, naming the file,
// the field and the value. A recipe that gives no size leaves the pot unknown, as before.
TEST(BedFile, StoredPotOutsideTheRecipeRangeIsRefused)
{
    const DemSystem sys = handMadeBed(50, 4);
    const std::string path = tmpPath("bad_pot.h5");
    struct Bad {
        std::string recipe, field, value;
    };
    for (const Bad& c : {Bad{"[pot]\ndiameter = inf\nheight = 0.1\n", "pot.diameter", "inf"},
                         Bad{"[pot]\ndiameter = 1e300\nheight = 0.1\n", "pot.diameter", "1e+300"},
                         Bad{"[pot]\ndiameter = nan\n", "pot.diameter", "nan"},
                         Bad{"[pot]\ndiameter = 11\n", "pot.diameter", "11"},
                         Bad{"[pot]\ndiameter = 0.05\nheight = inf\n", "pot.height", "inf"},
                         Bad{"[pot]\ndiameter = 0.05\nheight = -0.1\n", "pot.height", "-0.1"},
                         Bad{"[pot]\ndiameter = \"wide\\u001b[31m\"\n", "pot.diameter", "\"wide\\u001b[31m\""}}) {
        writeBed(path, sys, c.recipe);
        try {
            readBedFile(path);
            ADD_FAILURE() << "accepted a stored recipe of " << c.recipe;
        } catch (const DemError& e) {
            const std::string m = e.what();
            EXPECT_EQ(m.rfind(path + ": ", 0), 0u) << m;
            EXPECT_NE(m.find(c.field + " = " + c.value + ":"), std::string::npos) << m;
            EXPECT_NE(m.find("[0.001, "), std::string::npos) << "the range allowed: " << m;
            EXPECT_EQ(m.find('\x1b'), std::string::npos) << "no raw escape: " << m;
        }
    }
    writeBed(path, sys, "[pour]\nmass_rate = 1.0\n");
    const StoredBed b = readBedFile(path);
    EXPECT_FALSE(b.potDiameter || b.potHeight);
    std::filesystem::remove(path);
}
