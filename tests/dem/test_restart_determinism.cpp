// Checkpoints restart bit-exactly, results do not depend on the thread count,
// and damaged checkpoints are refused with a message.
#include "dem_test_support.hpp"
#include "sinterbed/dem/io/bed_file.hpp"
#include "sinterbed/dem/pour/pour_settle.hpp"
#include "sinterbed/dem/recipe.hpp"

#include <gtest/gtest.h>
#include <omp.h>

#include <filesystem>
#include <fstream>
#include <functional>
#include <unistd.h>

using namespace sinterbed::dem;

namespace {

// the small glass pour with a rolling law, whose state the checkpoint must carry too
const std::string kRecipe =
    sinterbed::dem::testing::smallGlassPour(7, "rolling = \"elastic-plastic\"\nrolling_friction = 0.1\n");

struct PourRun : sinterbed::dem::testing::RecipePour {
    explicit PourRun(std::size_t parallelMin = 2000) : RecipePour(kRecipe, parallelMin) {}
};

std::vector<double> state(const DemSystem& s) { return sinterbed::dem::testing::trajectoryState(s); }

std::string tmpPath(const std::string& name)
{
    return (std::filesystem::temp_directory_path() / ("sinterbed_dem_" + name)).string();
}

} // namespace

TEST(Restart, CheckpointedRunFollowsTheSameTrajectory)
{
    const std::uint64_t total = 4000, half = 1700;
    PourRun a;
    a.pour->run(nullptr, {}, 0.5, total);
    ASSERT_GT(a.sys.p.size(), 100u);

    PourRun b;
    b.pour->run(nullptr, {}, 0.5, half);
    const std::string path = tmpPath("restart.h5");
    writeCheckpoint(path, b.sys, b.pour->state(), RunMetadata{b.recipe.text});
    PourRun c;
    readCheckpoint(path, c.sys, c.pour->state(), c.recipe.text);
    EXPECT_EQ(c.sys.stepCount, half);
    c.pour->run(nullptr, {}, 0.5, total);
    EXPECT_EQ(c.sys.stepCount, a.sys.stepCount);
    EXPECT_EQ(state(c.sys), state(a.sys)); // bit-identical
    std::filesystem::remove(path);
}

// `sinterbed run` names the user's recipe path in a comment of the pack recipe it writes, so the
// same run started again from another directory differs from its checkpoint only in comments
// and layout; it must still continue, and along the same trajectory.
TEST(Restart, RecipeDifferingOnlyInCommentsAndLayoutResumes)
{
    const std::uint64_t total = 3000, half = 1200;
    PourRun a;
    a.pour->run(nullptr, {}, 0.5, total);

    PourRun b;
    b.pour->run(nullptr, {}, 0.5, half);
    const std::string path = tmpPath("restart_comments.h5");
    writeCheckpoint(path, b.sys, b.pour->state(), RunMetadata{"# written from recipes/a.toml\n" + b.recipe.text});
    std::string relaid = "# written from /elsewhere/recipes/a.toml\n" + b.recipe.text;
    relaid.replace(relaid.find("youngs_modulus = 1e7"), 20, "youngs_modulus = 10000000.0  # the same value");
    PourRun c;
    readCheckpoint(path, c.sys, c.pour->state(), relaid);
    EXPECT_EQ(c.sys.stepCount, half);
    c.pour->run(nullptr, {}, 0.5, total);
    EXPECT_EQ(state(c.sys), state(a.sys));
    std::filesystem::remove(path);
}

TEST(Determinism, SameResultOnOneAndTwoThreads)
{
    const int saved = omp_get_max_threads();
    omp_set_num_threads(1);
    PourRun one(0);
    one.pour->run(nullptr, {}, 0.5, 3000);
    omp_set_num_threads(2);
    PourRun two(0);
    two.pour->run(nullptr, {}, 0.5, 3000);
    omp_set_num_threads(saved);
    EXPECT_EQ(state(one.sys), state(two.sys));
}

TEST(Checkpoint, CorruptedOrTruncatedFileIsRefused)
{
    PourRun b;
    b.pour->run(nullptr, {}, 0.5, 800);
    const std::string path = tmpPath("good.h5");
    writeCheckpoint(path, b.sys, b.pour->state(), RunMetadata{b.recipe.text});
    const auto size = std::filesystem::file_size(path);
    std::string bytes(size, '\0');
    std::ifstream(path, std::ios::binary).read(bytes.data(), size);

    auto expectRefused = [&](const std::string& content, const std::string& what) {
        const std::string bad = tmpPath("bad.h5");
        std::ofstream(bad, std::ios::binary).write(content.data(), content.size());
        PourRun c;
        try {
            readCheckpoint(bad, c.sys, c.pour->state(), c.recipe.text);
            ADD_FAILURE() << what << ": accepted";
        } catch (const DemError& e) {
            EXPECT_NE(std::string(e.what()).find("refusing checkpoint"), std::string::npos) << e.what();
        }
        std::filesystem::remove(bad);
    };
    expectRefused(bytes.substr(0, size / 2), "truncated to half");
    expectRefused(bytes.substr(0, 100), "truncated to 100 bytes");
    // Flip bytes in the bulk data (past the superblock and object headers).
    for (double at : {0.5, 0.75, 0.95}) {
        std::string flipped = bytes;
        for (std::size_t k = 0; k < 16; ++k) flipped[static_cast<std::size_t>(at * size) + k] ^= 0x5A;
        expectRefused(flipped, "bytes flipped");
    }
    expectRefused("not an HDF5 file at all", "garbage");
    // A checkpoint from another recipe (another value) is refused too.
    {
        PourRun c;
        std::string other = b.recipe.text;
        other.replace(other.find("friction = 0.39"), 15, "friction = 0.40");
        EXPECT_THROW(readCheckpoint(path, c.sys, c.pour->state(), other), DemError);
    }
    std::filesystem::remove(path);
}

// A checkpoint whose checksum is right but one of whose arrays is short (a faulty writer, a
// file made by hand) is refused by name before any of it is used: a short force array had
// corrupted the heap, a short velocity or mass array had been taken as it was.
TEST(Checkpoint, AnArrayOfTheWrongLengthIsRefusedEvenWithAGoodChecksum)
{
    PourRun b;
    b.pour->run(nullptr, {}, 0.5, 800);
    ASSERT_GT(b.sys.p.size(), 10u);
    ASSERT_GT(b.sys.nl.partner.size(), 10u);
    using Cut = std::function<void(DemSystem&)>;
    const std::vector<std::pair<std::string, Cut>> cuts = {
        {"force", [](DemSystem& s) { s.p.f.pop_back(); }},
        {"torque", [](DemSystem& s) { s.p.t.pop_back(); }},
        {"velocity", [](DemSystem& s) { s.p.v.pop_back(); }},
        {"angular velocity", [](DemSystem& s) { s.p.w.pop_back(); }},
        {"mass", [](DemSystem& s) { s.p.mass.pop_back(); }},
        {"inverse mass", [](DemSystem& s) { s.p.invMass.pop_back(); }},
        {"inverse inertia", [](DemSystem& s) { s.p.invInertia.pop_back(); }},
        {"liquid", [](DemSystem& s) { s.p.liquid.pop_back(); }},
        {"positions at the list build", [](DemSystem& s) { s.p.xAtBuild.pop_back(); }},
        {"contact flags", [](DemSystem& s) { s.nl.active.pop_back(); }},
        {"a partner beyond the particles", [](DemSystem& s) { s.nl.partner[3] = static_cast<std::uint32_t>(s.p.size()); }},
        {"block starts", [](DemSystem& s) { s.nl.blockStart.back() += 1; }},
    };
    for (const auto& [what, cut] : cuts) {
        PourRun a;
        a.pour->run(nullptr, {}, 0.5, 800);
        cut(a.sys);
        const std::string path = tmpPath("short_" + std::to_string(::getpid()) + ".h5");
        writeCheckpoint(path, a.sys, a.pour->state(), RunMetadata{a.recipe.text});
        PourRun c;
        try {
            readCheckpoint(path, c.sys, c.pour->state(), c.recipe.text);
            ADD_FAILURE() << what << ": accepted";
        } catch (const DemError& e) {
            EXPECT_NE(std::string(e.what()).find("inconsistent array sizes"), std::string::npos) << what << ": " << e.what();
        }
        std::filesystem::remove(path);
    }
}
