// Material files: the shipped sets carry the published values, and every field is validated
// with an error naming the field, the value and what is allowed.

#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "sinterbed/granulation/data_dir.hpp"
#include "sinterbed/granulation/input_error.hpp"
#include "sinterbed/granulation/material_file.hpp"

namespace sinterbed::granulation {
namespace {

constexpr double kPi = 3.14159265358979323846;

TEST(MaterialFile, ShippedGlassBeadsCarryThePublishedValues) {
  const MaterialSet three = loadMaterialByName("glass_beads_3mm");
  EXPECT_EQ(three.name, "glass_beads_3mm");
  EXPECT_DOUBLE_EQ(three.static_friction, 0.39);
  EXPECT_DOUBLE_EQ(three.restitution, 0.77);
  EXPECT_DOUBLE_EQ(three.rolling_resistance, 0.0);
  EXPECT_DOUBLE_EQ(three.young_modulus_pa, 1e7);
  EXPECT_TRUE(std::holds_alternative<NoAdhesion>(three.adhesion));
  const MaterialSet six = loadMaterialByName("glass_beads_6mm");
  EXPECT_DOUBLE_EQ(six.static_friction, 0.29);
  EXPECT_DOUBLE_EQ(six.restitution, 0.73);
  // Assumed (garbled in the study): soda-lime glass.
  EXPECT_DOUBLE_EQ(six.density_kg_m3, 2500.0);
}

TEST(MaterialFile, ShippedBaseCaseSinterCarriesThePublishedValues) {
  const MaterialSet m = loadMaterialByName("base_case_sinter");
  EXPECT_DOUBLE_EQ(m.density_kg_m3, 2000.0);
  EXPECT_DOUBLE_EQ(m.static_friction, 1.0);
  EXPECT_DOUBLE_EQ(m.restitution, 0.1);
  EXPECT_DOUBLE_EQ(m.rolling_resistance, 0.15);
  EXPECT_GE(m.young_modulus_pa, 0.1e6);  // published range 0.1-1 MPa
  EXPECT_LE(m.young_modulus_pa, 1.0e6);
  const auto& adhesion = std::get<ConstantForceFraction>(m.adhesion);
  EXPECT_GE(adhesion.force_fraction, 0.05);  // published range 0.05-0.5
  EXPECT_LE(adhesion.force_fraction, 0.5);
  EXPECT_EQ(adhesionLawName(m.adhesion), "constant_force_fraction");
}

TEST(MaterialFile, AllShippedNamesAreListedAndUnknownOnesRefusedWithTheList) {
  const std::vector<std::string> names = availableNames(materialsDir());
  for (const char* n : {"base_case_sinter", "glass_beads_3mm", "glass_beads_6mm"}) {
    EXPECT_NE(std::find(names.begin(), names.end(), n), names.end()) << n;
  }
  try {
    loadMaterialByName("granite");
    FAIL();
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("unknown material 'granite'"), std::string::npos) << message;
    EXPECT_NE(message.find("glass_beads_3mm"), std::string::npos) << message;
  }
}

const char* const kValid = R"(
[material]
name = "test_material"
description = "for the tests"
density_kg_m3 = 2000.0
young_modulus_pa = 1.05e5
poisson_ratio = 0.25
static_friction = 1.0
rolling_resistance = 0.15
restitution = 0.1

[adhesion]
law = "constant_force_fraction"
force_fraction = 0.1
range_mm = 0.1
)";

// kValid with the line starting "key =" replaced by `line` (or removed when line is empty).
std::string replaceLine(std::string text, const std::string& key, const std::string& line) {
  const std::size_t at = text.find("\n" + key + " =");
  EXPECT_NE(at, std::string::npos) << key;
  const std::size_t end = text.find('\n', at + 1);
  return text.replace(at + 1, end - at - 1, line);
}

std::string refusal(const std::string& text) {
  try {
    parseMaterialToml(text, "test.toml");
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(MaterialFile, ValidTextParsesWithUnitsConverted) {
  const MaterialSet m = parseMaterialToml(kValid, "test.toml");
  EXPECT_EQ(m.name, "test_material");
  EXPECT_EQ(std::get<ConstantForceFraction>(m.adhesion).range_m, 0.1 * 1e-3);
  const std::string bridge = replaceLine(
      replaceLine(replaceLine(kValid, "law", "law = \"capillary_bridge\""), "force_fraction",
                  "surface_tension_n_m = 0.072\nbridge_volume_mm3 = 2\ncontact_angle_deg = 30"),
      "range_mm", "");
  const auto b = std::get<CapillaryBridge>(parseMaterialToml(bridge, "t").adhesion);
  EXPECT_DOUBLE_EQ(b.bridge_volume_m3, 2e-9);
  EXPECT_NEAR(b.contact_angle_rad, kPi / 6, 1e-15);
  EXPECT_DOUBLE_EQ(b.surface_tension_n_m, 0.072);
}

TEST(MaterialFile, IntegersAreAcceptedForNumbers) {
  const MaterialSet m =
      parseMaterialToml(replaceLine(kValid, "density_kg_m3", "density_kg_m3 = 2000"), "t");
  EXPECT_DOUBLE_EQ(m.density_kg_m3, 2000.0);
}

struct BadField {
  std::string key;
  std::string line;      // replaces the key's line ("" removes it)
  std::string expected;  // in the message: field, value, what is allowed
};

class MaterialFieldValidation : public ::testing::TestWithParam<BadField> {};

TEST_P(MaterialFieldValidation, NamesTheFieldTheValueAndWhatIsAllowed) {
  const BadField& bad = GetParam();
  const std::string message = refusal(replaceLine(kValid, bad.key, bad.line));
  EXPECT_NE(message.find("test.toml"), std::string::npos) << message;
  EXPECT_NE(message.find(bad.expected), std::string::npos) << message;
  EXPECT_NE(message.find("allowed"), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    EachField, MaterialFieldValidation,
    ::testing::Values(
        BadField{"name", "name = \"Glass Beads\"", "material.name = \"Glass Beads\""},
        BadField{"name", "name = 3", "material.name = 3: allowed a non-empty string"},
        BadField{"name", "", "material.name is missing"},
        BadField{"description", "description = 1", "material.description = 1: allowed a non-empty string"},
        BadField{"density_kg_m3", "density_kg_m3 = 0", "material.density_kg_m3 = 0: allowed [1, 25000] kg/m3"},
        BadField{"density_kg_m3", "density_kg_m3 = -2000", "material.density_kg_m3 = -2000"},
        BadField{"density_kg_m3", "density_kg_m3 = 30000", "material.density_kg_m3 = 30000"},
        BadField{"density_kg_m3", "density_kg_m3 = \"heavy\"", "material.density_kg_m3 = \"heavy\": allowed a number"},
        BadField{"density_kg_m3", "density_kg_m3 = nan", "material.density_kg_m3 = nan"},
        BadField{"density_kg_m3", "", "material.density_kg_m3 is missing"},
        BadField{"young_modulus_pa", "young_modulus_pa = 0", "material.young_modulus_pa = 0: allowed [1000, 1e+12] Pa"},
        BadField{"young_modulus_pa", "", "material.young_modulus_pa is missing"},
        BadField{"density_kg_m3", "density_kg_m3 = 1e-300", "material.density_kg_m3 = 1e-300: allowed [1, 25000] kg/m3"},
        BadField{"young_modulus_pa", "young_modulus_pa = 1e-300", "material.young_modulus_pa = 1e-300"},
        BadField{"poisson_ratio", "poisson_ratio = 0.5", "material.poisson_ratio = 0.5: allowed [0, 0.5)"},
        BadField{"poisson_ratio", "poisson_ratio = -0.1", "material.poisson_ratio = -0.1"},
        BadField{"static_friction", "static_friction = -0.1", "material.static_friction = -0.1: allowed [0, 5]"},
        BadField{"static_friction", "static_friction = 6", "material.static_friction = 6"},
        BadField{"rolling_resistance", "rolling_resistance = 1.5", "material.rolling_resistance = 1.5: allowed [0, 1]"},
        BadField{"rolling_resistance", "rolling_resistance = -0.01", "material.rolling_resistance = -0.01"},
        BadField{"restitution", "restitution = 0", "material.restitution = 0: allowed (0, 1]"},
        BadField{"restitution", "restitution = 1.1", "material.restitution = 1.1"},
        BadField{"restitution", "restitution = [0.1]", "material.restitution = an array: allowed a number"},
        BadField{"restitution", "restituion = 0.1", "unknown key material.restituion"},
        BadField{"law", "law = \"glue\"", "adhesion.law = \"glue\": allowed \"none\""},
        BadField{"law", "law = \"none\"", "unknown key adhesion.force_fraction"},
        BadField{"law", "", "adhesion.law is missing"},
        BadField{"force_fraction", "force_fraction = 1.5", "adhesion.force_fraction = 1.5: allowed [0, 1]"},
        BadField{"force_fraction", "force_fraction = -0.05", "adhesion.force_fraction = -0.05"},
        BadField{"range_mm", "range_mm = 0", "adhesion.range_mm = 0: allowed (0, 100] mm"},
        BadField{"range_mm", "", "adhesion.range_mm is missing"}),
    [](const ::testing::TestParamInfo<BadField>& info) {
      return info.param.key + "_" + std::to_string(info.index);
    });

// The other adhesion laws' fields, each in a valid [adhesion] table of its own law.
struct BadAdhesion {
  std::string table;     // the whole [adhesion] table
  std::string expected;
};

class AdhesionFieldValidation : public ::testing::TestWithParam<BadAdhesion> {};

TEST_P(AdhesionFieldValidation, NamesTheFieldTheValueAndWhatIsAllowed) {
  const std::string text = std::string(kValid).substr(0, std::string(kValid).find("[adhesion]")) +
                           GetParam().table;
  const std::string message = refusal(text);
  EXPECT_NE(message.find(GetParam().expected), std::string::npos) << message;
  EXPECT_NE(message.find("allowed"), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    EachLaw, AdhesionFieldValidation,
    ::testing::Values(
        BadAdhesion{"[adhesion]\nlaw = \"linear_cohesion\"\npull_off_force_n = -1\npull_off_distance_mm = 1.4\n",
                    "adhesion.pull_off_force_n = -1: allowed [0, 1000] N"},
        BadAdhesion{"[adhesion]\nlaw = \"linear_cohesion\"\npull_off_force_n = 0.0095\npull_off_distance_mm = 0\n",
                    "adhesion.pull_off_distance_mm = 0"},
        BadAdhesion{"[adhesion]\nlaw = \"jkr_cohesion\"\ncohesion_energy_density_j_m3 = -5\n",
                    "adhesion.cohesion_energy_density_j_m3 = -5: allowed [0, 1e+09] J/m3"},
        BadAdhesion{"[adhesion]\nlaw = \"jkr_cohesion\"\n", "adhesion.cohesion_energy_density_j_m3 is missing"},
        BadAdhesion{"[adhesion]\nlaw = \"linear_cohesion\"\npull_off_force_n = 1e300\npull_off_distance_mm = 1.4\n",
                    "adhesion.pull_off_force_n = 1e+300: allowed [0, 1000] N"},
        BadAdhesion{"[adhesion]\nlaw = \"jkr_cohesion\"\ncohesion_energy_density_j_m3 = 1e300\n",
                    "adhesion.cohesion_energy_density_j_m3 = 1e+300"},
        BadAdhesion{"[adhesion]\nlaw = \"capillary_bridge\"\nsurface_tension_n_m = 0\nbridge_volume_mm3 = 1\ncontact_angle_deg = 20\n",
                    "adhesion.surface_tension_n_m = 0: allowed (0, 5] N/m"},
        BadAdhesion{"[adhesion]\nlaw = \"capillary_bridge\"\nsurface_tension_n_m = 0.07\nbridge_volume_mm3 = 1e300\ncontact_angle_deg = 20\n",
                    "adhesion.bridge_volume_mm3 = 1e+300"},
        BadAdhesion{"[adhesion]\nlaw = \"capillary_bridge\"\nsurface_tension_n_m = -0.07\nbridge_volume_mm3 = 1\ncontact_angle_deg = 20\n",
                    "adhesion.surface_tension_n_m = -0.07"},
        BadAdhesion{"[adhesion]\nlaw = \"capillary_bridge\"\nsurface_tension_n_m = 0.07\nbridge_volume_mm3 = 0\ncontact_angle_deg = 20\n",
                    "adhesion.bridge_volume_mm3 = 0: allowed (0, 1000] mm3"},
        BadAdhesion{"[adhesion]\nlaw = \"capillary_bridge\"\nsurface_tension_n_m = 0.07\nbridge_volume_mm3 = 1\ncontact_angle_deg = 90\n",
                    "adhesion.contact_angle_deg = 90: allowed [0, 90) degrees"},
        BadAdhesion{"", "[adhesion] is missing"},
        BadAdhesion{"[[adhesion]]\nlaw = \"none\"\n", "[adhesion] is not a table"},
        BadAdhesion{"[adhesion]\nlaw = \"none\"\n[extra]\nx = 1\n", "unknown table [extra]"}),
    [](const ::testing::TestParamInfo<BadAdhesion>& info) {
      return "case_" + std::to_string(info.index);
    });

// A moist material: kValid's [material] with its moisture, and `adhesion` as its [adhesion]
// table ("" for none).
std::string moist(const std::string& moisture, const std::string& adhesion) {
  const std::string valid(kValid);
  return valid.substr(0, valid.find("[adhesion]")) + moisture + "\n" + adhesion;
}

TEST(MaterialFile, ShippedBaseCaseDeclaresThePublishedMoisture) {
  const MaterialSet m = loadMaterialByName("base_case_sinter");
  ASSERT_TRUE(m.moisture.has_value());
  EXPECT_DOUBLE_EQ(m.moisture->moisture_percent, 5.5);  // the study's optimum moisture
  EXPECT_GT(m.moisture->free_water_fraction, 0.0);
  EXPECT_LE(m.moisture->free_water_fraction, 1.0);
  // dry beads declare none
  EXPECT_FALSE(loadMaterialByName("glass_beads_3mm").moisture.has_value());
}

TEST(MaterialFile, MoistureGivesTheFreeWaterAsAShareOfTheGranuleVolume) {
  const MaterialSet m = parseMaterialToml(
      moist("moisture_percent = 5.5\nfree_water_fraction = 0.2", ""), "t");
  // 5.5 % of a 2000 kg/m3 wet granule's mass is water: 110 kg per m3 of granules, 0.1103 m3
  // of water at 997 kg/m3; a fifth of it on the surfaces
  EXPECT_NEAR(freeLiquidFraction(m), 0.2 * 110.0 / 997.0, 1e-12);
  // no [adhesion]: bridges of water (surface tension at room temperature, perfect wetting)
  const auto& b = std::get<CapillaryBridge>(m.adhesion);
  EXPECT_DOUBLE_EQ(b.surface_tension_n_m, 0.072);
  EXPECT_DOUBLE_EQ(b.contact_angle_rad, 0.0);
  EXPECT_DOUBLE_EQ(b.bridge_volume_m3, 0.0);  // from the moisture
  EXPECT_DOUBLE_EQ(b.bridge_fraction, 0.1);
  EXPECT_DOUBLE_EQ(freeLiquidFraction(parseMaterialToml(kValid, "t")), 0.0);  // declares none
  // a law of its own is kept; a capillary one takes its water from the granules
  const MaterialSet ff = parseMaterialToml(
      moist("moisture_percent = 8\nfree_water_fraction = 0", "[adhesion]\nlaw = \"constant_force_fraction\"\n"
            "force_fraction = 0.1\nrange_mm = 0.1\n"), "t");
  EXPECT_TRUE(std::holds_alternative<ConstantForceFraction>(ff.adhesion));
  const auto cb = std::get<CapillaryBridge>(parseMaterialToml(
      moist("moisture_percent = 8\nfree_water_fraction = 0.5", "[adhesion]\nlaw = \"capillary_bridge\"\n"
            "surface_tension_n_m = 0.5\ncontact_angle_deg = 30\nbridge_fraction = 0.25\n"), "t").adhesion);
  EXPECT_DOUBLE_EQ(cb.surface_tension_n_m, 0.5);
  EXPECT_DOUBLE_EQ(cb.bridge_fraction, 0.25);
  EXPECT_NEAR(cb.contact_angle_rad, kPi / 6, 1e-15);
}

struct BadMoisture {
  std::string moisture, adhesion, expected;
};

class MoistureFieldValidation : public ::testing::TestWithParam<BadMoisture> {};

TEST_P(MoistureFieldValidation, NamesTheFieldTheValueAndWhatIsAllowed) {
  const std::string message = refusal(moist(GetParam().moisture, GetParam().adhesion));
  EXPECT_NE(message.find("test.toml"), std::string::npos) << message;
  EXPECT_NE(message.find(GetParam().expected), std::string::npos) << message;
  EXPECT_NE(message.find("allowed"), std::string::npos) << message;
}

const char* const kMoistBridge = "[adhesion]\nlaw = \"capillary_bridge\"\nsurface_tension_n_m = 0.072\ncontact_angle_deg = 0\n";
const char* const kFixedBridge =
    "[adhesion]\nlaw = \"capillary_bridge\"\nsurface_tension_n_m = 0.072\nbridge_volume_mm3 = 1\ncontact_angle_deg = 0\n";

INSTANTIATE_TEST_SUITE_P(
    EachField, MoistureFieldValidation,
    ::testing::Values(
        BadMoisture{"moisture_percent = 0\nfree_water_fraction = 0.1", "",
                    "material.moisture_percent = 0: allowed (0, 50) %"},
        BadMoisture{"moisture_percent = 55\nfree_water_fraction = 0.1", "", "material.moisture_percent = 55"},
        BadMoisture{"moisture_percent = -5.5\nfree_water_fraction = 0.1", "", "material.moisture_percent = -5.5"},
        BadMoisture{"moisture_percent = \"5.5 %\"\nfree_water_fraction = 0.1", "",
                    "material.moisture_percent = \"5.5 %\": allowed a number"},
        BadMoisture{"moisture_percent = 5.5", "", "material.free_water_fraction is missing: allowed [0, 1]"},
        BadMoisture{"moisture_percent = 5.5\nfree_water_fraction = 1.5", "", "material.free_water_fraction = 1.5"},
        BadMoisture{"moisture_percent = 5.5\nfree_water_fraction = -0.1", "", "material.free_water_fraction = -0.1"},
        BadMoisture{"free_water_fraction = 0.1", kFixedBridge,
                    "material.free_water_fraction is given: allowed only with material.moisture_percent"},
        BadMoisture{"moisture_percent = 5.5\nfree_water_fraction = 0.1", kFixedBridge,
                    "adhesion.bridge_volume_mm3 is given: allowed only for a material without material.moisture_percent"},
        BadMoisture{"", std::string(kFixedBridge) + "bridge_fraction = 0.2\n",
                    "adhesion.bridge_fraction is given: allowed only with material.moisture_percent"},
        BadMoisture{"moisture_percent = 5.5\nfree_water_fraction = 0.1", std::string(kMoistBridge) + "bridge_fraction = 0.7\n",
                    "adhesion.bridge_fraction = 0.7: allowed (0, 0.5]"},
        BadMoisture{"moisture_percent = 5.5\nfree_water_fraction = 0.1", std::string(kMoistBridge) + "bridge_fraction = 0\n",
                    "adhesion.bridge_fraction = 0"}),
    [](const ::testing::TestParamInfo<BadMoisture>& info) { return "case_" + std::to_string(info.index); });

TEST(MaterialFile, MalformedTomlIsRefusedWithItsLine) {
  const std::string message = refusal("[material]\nname = \"x\"\ndensity_kg_m3 = = 3\n");
  EXPECT_NE(message.find("test.toml:3:"), std::string::npos) << message;
  EXPECT_NE(message.find("not valid TOML"), std::string::npos) << message;
}

TEST(MaterialFile, MissingFileIsRefused) {
  EXPECT_THROW(loadMaterialFile("/nonexistent/material.toml"), InputError);
}

}  // namespace
}  // namespace sinterbed::granulation
