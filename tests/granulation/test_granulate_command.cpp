// The `granulate` command end to end, through CLI11 as main() will call it.

#include <gtest/gtest.h>

#include <CLI/CLI.hpp>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

void addGranulateCommand(CLI::App& app);  // app/command_granulate.cpp

namespace {

// Runs `sinterbed granulate <args>`; returns the exit code as app/main.cpp would.
int runGranulate(std::vector<std::string> args) {
  CLI::App app("sinterbed");
  addGranulateCommand(app);
  args.insert(args.begin(), "granulate");
  std::vector<std::string> reversed(args.rbegin(), args.rend());  // CLI11 parses a reversed vector
  try {
    app.parse(reversed);
  } catch (const CLI::ParseError& e) {
    return app.exit(e);
  } catch (const std::exception&) {
    return 1;
  }
  return 0;
}

std::vector<double> readDiameters(const std::string& path) {
  std::ifstream in(path);
  std::string header;
  std::getline(in, header);
  EXPECT_EQ(header, "diameter_m");
  std::vector<double> d;
  for (double x; in >> x;) d.push_back(x);
  return d;
}

std::string tempPath(const std::string& name) {
  return (std::filesystem::temp_directory_path() / ("sinterbed_granulate_test_" + name)).string();
}

TEST(GranulateCommand, WritesTheRequestedCountOfTruncatedDiametersReproducibly) {
  const std::string a = tempPath("a.csv"), b = tempPath("b.csv");
  ASSERT_EQ(runGranulate({"base_case", "--cut-mm", "0.5", "--count", "500", "--seed", "7", "-o", a}), 0);
  ASSERT_EQ(runGranulate({"base_case", "--cut-mm", "0.5", "--count", "500", "--seed", "7", "-o", b}), 0);
  const std::vector<double> da = readDiameters(a);
  ASSERT_EQ(da.size(), 500u);
  EXPECT_EQ(da, readDiameters(b));
  for (double d : da) {
    EXPECT_GE(d, 0.5e-3 * (1 - 1e-8));
    EXPECT_LE(d, 10e-3 * (1 + 1e-8));
  }
  std::remove(a.c_str());
  std::remove(b.c_str());
}

TEST(GranulateCommand, AlphaScalesTheSampledSizes) {
  const std::string path = tempPath("alpha.csv");
  ASSERT_EQ(runGranulate({"base_case", "--alpha", "2", "--count", "300", "-o", path}), 0);
  for (double d : readDiameters(path)) EXPECT_GE(d, 1.0e-3 * (1 - 1e-8));  // 0.5 mm cut x 2
  std::remove(path.c_str());
}

TEST(GranulateCommand, AlphaScalesEveryLawsSampleAsASimilarity) {
  // Coarse graining is a similarity: the same seed draws the same particles, each alpha times
  // larger, whatever the within-class law, so the sample's Sauter mean is alpha times the real
  // one and its count per kg 1 / alpha^3 times. A Rosin-Rammler curve fitted to the real sizes
  // and left with the real d63 shapes the enlarged classes differently (Sauter 6.56 mm, not
  // 2 x 3.73 mm).
  const std::string pid = std::to_string(::getpid());
  for (const std::string law : {"log-uniform", "number-log-uniform", "rosin-rammler"}) {
    const std::string one = tempPath("similar_1_" + law + pid + ".csv");
    const std::string two = tempPath("similar_2_" + law + pid + ".csv");
    ASSERT_EQ(runGranulate({"base_case", "--law", law, "--count", "2000", "--seed", "3", "-o", one}), 0);
    ASSERT_EQ(runGranulate({"base_case", "--law", law, "--alpha", "2", "--count", "2000", "--seed", "3",
                            "-o", two}),
              0);
    const std::vector<double> d1 = readDiameters(one), d2 = readDiameters(two);
    ASSERT_EQ(d1.size(), 2000u);
    ASSERT_EQ(d2.size(), 2000u);
    int dissimilar = 0;
    double cubes1 = 0, squares1 = 0, cubes2 = 0, squares2 = 0;
    for (std::size_t i = 0; i < d1.size(); ++i) {
      dissimilar += std::abs(d2[i] - 2.0 * d1[i]) > 1e-8 * d2[i];
      cubes1 += d1[i] * d1[i] * d1[i];
      squares1 += d1[i] * d1[i];
      cubes2 += d2[i] * d2[i] * d2[i];
      squares2 += d2[i] * d2[i];
    }
    EXPECT_EQ(dissimilar, 0) << law;
    EXPECT_NEAR((cubes2 / squares2) / (cubes1 / squares1), 2.0, 1e-8) << law;
    std::remove(one.c_str());
    std::remove(two.c_str());
  }
}

TEST(GranulateCommand, CountAndMassTogetherAreRefused) {
  EXPECT_NE(runGranulate({"base_case", "--count", "10", "--mass", "0.1"}), 0);
}

TEST(GranulateCommand, BadInputThrowsTheLibrarysErrorToMain) {
  EXPECT_EQ(runGranulate({"no_such_blend"}), 1);
  EXPECT_EQ(runGranulate({"base_case", "--law", "normal"}), 1);
  EXPECT_EQ(runGranulate({"base_case", "--cut-mm", "20"}), 1);
}

TEST(GranulateCommand, MaterialIsAFilePathOrAName) {
  const std::string good = tempPath("material.toml"), bad = tempPath("bad_material.toml");
  const std::string body = R"([adhesion]
law = "none"
)";
  std::ofstream(good) << "[material]\nname = \"beads\"\ndensity_kg_m3 = 2500\nyoung_modulus_pa = 1e7\n"
                         "poisson_ratio = 0.25\nstatic_friction = 0.4\nrolling_resistance = 0\n"
                         "restitution = 0.8\n" << body;
  std::ofstream(bad) << "[material]\nname = \"beads\"\ndensity_kg_m3 = -2500\nyoung_modulus_pa = 1e7\n"
                        "poisson_ratio = 0.25\nstatic_friction = 0.4\nrolling_resistance = 0\n"
                        "restitution = 0.8\n" << body;
  EXPECT_EQ(runGranulate({"base_case", "--material", good}), 0);
  EXPECT_EQ(runGranulate({"base_case", "--material", bad}), 1);        // read, and its density refused
  EXPECT_EQ(runGranulate({"base_case", "--material", good + ".missing"}), 1);
  EXPECT_EQ(runGranulate({"base_case", "--material", "glass_beads_3mm"}), 0);  // a name still works
  std::remove(good.c_str());
  std::remove(bad.c_str());
}

}  // namespace
