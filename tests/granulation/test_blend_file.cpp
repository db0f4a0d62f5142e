// Blend files: the shipped base case is the published table, and malformed tables are refused
// with the field named.

#include <gtest/gtest.h>

#include <string>

#include "published_base_case.hpp"
#include "sinterbed/granulation/blend_file.hpp"
#include "sinterbed/granulation/input_error.hpp"

namespace sinterbed::granulation {
namespace {

TEST(BlendFile, ShippedBaseCaseIsThePublishedTable) {
  const SieveTable file = loadBlendByName("base_case");
  const SieveTable published = test::publishedBaseCase(0.125);
  EXPECT_EQ(file.name, "base_case");
  EXPECT_DOUBLE_EQ(file.top_size_m, published.top_size_m);
  ASSERT_EQ(file.apertures_m.size(), published.apertures_m.size());
  for (std::size_t i = 0; i < file.apertures_m.size(); ++i) {
    EXPECT_DOUBLE_EQ(file.apertures_m[i], published.apertures_m[i]) << i;
    EXPECT_DOUBLE_EQ(file.retained_mass_percent[i], published.retained_mass_percent[i]) << i;
  }
  EXPECT_DOUBLE_EQ(file.pan_mass_percent, published.pan_mass_percent);
  EXPECT_DOUBLE_EQ(file.pan_lower_size_m, published.pan_lower_size_m);
}

const char* const kValid = R"(
[blend]
name = "test_blend"
top_size_mm = 10.0
apertures_mm = [4.75, 2.00, 1.00, 0.50, 0.25]
retained_mass_percent = [51.00, 39.64, 7.85, 1.23, 0.18]
pan_mass_percent = 0.08
pan_lower_size_mm = 0.125
)";

std::string replaceLine(std::string text, const std::string& key, const std::string& line) {
  const std::size_t at = text.find("\n" + key + " =");
  EXPECT_NE(at, std::string::npos) << key;
  const std::size_t end = text.find('\n', at + 1);
  return text.replace(at + 1, end - at - 1, line);
}

std::string refusal(const std::string& text) {
  try {
    parseBlendToml(text, "blend.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

struct BadBlend {
  std::string key;
  std::string line;
  std::string expected;
};

class BlendFieldValidation : public ::testing::TestWithParam<BadBlend> {};

TEST_P(BlendFieldValidation, NamesTheFieldTheValueAndWhatIsAllowed) {
  const std::string message = refusal(replaceLine(kValid, GetParam().key, GetParam().line));
  EXPECT_NE(message.find("blend.toml"), std::string::npos) << message;
  EXPECT_NE(message.find(GetParam().expected), std::string::npos) << message;
  EXPECT_NE(message.find("allowed"), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    EachField, BlendFieldValidation,
    ::testing::Values(
        BadBlend{"apertures_mm", "apertures_mm = [4.75, 1.00, 2.00, 0.50, 0.25]", "apertures_mm[2] = 2: allowed a size below apertures_mm[1] = 1"},
        BadBlend{"apertures_mm", "apertures_mm = [4.75, 2.00, 1.00, 0.50, -0.25]", "blend.apertures_mm[4] = -0.25"},
        BadBlend{"apertures_mm", "apertures_mm = [4.75, 2.00, 1.00, 0.50, \"fine\"]", "blend.apertures_mm[4] = \"fine\": allowed a number"},
        BadBlend{"apertures_mm", "apertures_mm = 4.75", "blend.apertures_mm = 4.75: allowed an array of numbers"},
        BadBlend{"apertures_mm", "apertures_mm = [12.0, 2.00, 1.00, 0.50, 0.25]", "apertures_mm[0] = 12: allowed a size below top_size_mm = 10"},
        BadBlend{"retained_mass_percent", "retained_mass_percent = [51.00, -1.0, 7.85, 1.23, 0.18]", "blend.retained_mass_percent[1] = -1: allowed [0, 100] mass %"},
        BadBlend{"retained_mass_percent", "retained_mass_percent = [41.00, 39.64, 7.85, 1.23, 0.18]", "sum to 89.98: allowed 100 +- 0.5"},
        BadBlend{"retained_mass_percent", "retained_mass_percent = [51.00, 39.64, 7.85, 1.41]", "retained_mass_percent has 4 entries"},
        BadBlend{"pan_mass_percent", "pan_mass_percent = -0.08", "blend.pan_mass_percent = -0.08"},
        BadBlend{"top_size_mm", "", "blend.top_size_mm is missing"},
        BadBlend{"top_size_mm", "top_size_mm = 0", "blend.top_size_mm = 0: allowed [0.001, 1000] mm"},
        BadBlend{"top_size_mm", "top_size_mm = 1e300", "blend.top_size_mm = 1e+300: allowed [0.001, 1000] mm"},
        BadBlend{"pan_lower_size_mm", "pan_lower_size_mm = 1e-300", "blend.pan_lower_size_mm = 1e-300: allowed [0.001, 1000] mm"},
        BadBlend{"pan_lower_size_mm", "pan_lower_size_mm = 0.3", "pan_lower_size_mm = 0.3: allowed a size of at least 0.001 mm and below the finest aperture 0.25 mm"},
        BadBlend{"pan_lower_size_mm", "", "blend.pan_lower_size_mm is missing"},
        BadBlend{"name", "", "blend.name is missing"},
        BadBlend{"name", "nmae = \"x\"", "unknown key blend.nmae"}),
    [](const ::testing::TestParamInfo<BadBlend>& info) {
      return info.param.key + "_" + std::to_string(info.index);
    });

TEST(BlendFile, UnknownBlendNameIsRefusedWithTheList) {
  try {
    loadBlendByName("high_concentrate");
    FAIL();
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("unknown blend 'high_concentrate'"), std::string::npos) << message;
    EXPECT_NE(message.find("base_case"), std::string::npos) << message;
  }
}

TEST(BlendFile, MissingBlendTableIsRefused) {
  EXPECT_NE(refusal("name = \"x\"\n").find("unknown table [name]"), std::string::npos);
  EXPECT_NE(refusal("").find("[blend] is missing"), std::string::npos);
}

}  // namespace
}  // namespace sinterbed::granulation
