#include "sinterbed/granulation/material_file.hpp"

#include <fmt/format.h>

#include <limits>

#include "sinterbed/granulation/input_error.hpp"
#include "sinterbed/config/message_text.hpp"
#include "toml_fields.hpp"

namespace sinterbed::granulation {

using config::messageText;
namespace {

using detail::Allowed;
using detail::FieldReader;

constexpr double kMm = 1e-3;
constexpr double kMm3 = 1e-9;
constexpr double kPi = 3.14159265358979323846;

// The ranges are what the models can take, with room for calibration, not what is typical:
// density from 1 kg/m3 (a granule lighter than air does not pour; the DEM's own lower bound) up
// to osmium's 22,590 kg/m3; Young's modulus from 1 kPa (softer than any gel; the DEM's lower
// bound) to 1 TPa (diamond); Poisson below 0.5 (incompressible breaks Hertz); restitution above
// 0 (the damping uses ln e).
constexpr Allowed kDensity{1.0, 25000.0, true, true, "kg/m3"};
constexpr Allowed kYoungModulus{1e3, 1e12, true, true, "Pa"};
constexpr Allowed kPoissonRatio{0.0, 0.5, true, false, ""};
constexpr Allowed kStaticFriction{0.0, 5.0, true, true, ""};
constexpr Allowed kRollingResistance{0.0, 1.0, true, true, ""};
constexpr Allowed kRestitution{0.0, 1.0, false, true, ""};
constexpr Allowed kForceFraction{0.0, 1.0, true, true, ""};
constexpr Allowed kRangeMm{0.0, 100.0, false, true, "mm"};
// Cohesion bounded far above what moist granules show (mN forces, 1e5 J/m3), so that 1e300
// is refused: a pull-off force of 1 kN, an energy density of 1 GPa (the strength of steel), a
// surface tension of 5 N/m (molten iron's is 1.9; a liquid has one above 0), a bridge of
// 1000 mm3 (a 12 mm granule's volume).
constexpr Allowed kForceN{0.0, 1e3, true, true, "N"};
constexpr Allowed kEnergyDensity{0.0, 1e9, true, true, "J/m3"};
constexpr Allowed kSurfaceTension{0.0, 5.0, false, true, "N/m"};
constexpr Allowed kVolumeMm3{0.0, 1e3, false, true, "mm3"};
constexpr Allowed kContactAngleDeg{0.0, 90.0, true, false, "degrees"};
// Moisture on the wet basis: green sinter blends hold 5-9 %; above 50 % water by mass a
// "granule" is a slurry. The share of it that is free surface water is a fraction.
constexpr Allowed kMoisturePercent{0.0, 50.0, false, false, "% (water mass / wet granule mass)"};
constexpr Allowed kFreeWaterFraction{0.0, 1.0, true, true, "(share of the moisture on the granule surfaces)"};
// A bridge takes at most half of each granule's free water (the DEM's own bound): a granule
// touches several neighbours at once.
constexpr Allowed kBridgeFraction{0.0, 0.5, false, true, "(share of each granule's free water)"};

constexpr std::string_view kLawNames =
    "\"none\", \"constant_force_fraction\", \"linear_cohesion\", \"jkr_cohesion\", "
    "\"capillary_bridge\"";

bool isIdentifier(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}

AdhesionLaw readAdhesion(const FieldReader& adhesion, bool moist) {
  const std::string law = adhesion.string("law");
  if (law == "none") {
    adhesion.rejectUnknownKeys({"law"});
    return NoAdhesion{};
  }
  if (law == "constant_force_fraction") {
    adhesion.rejectUnknownKeys({"law", "force_fraction", "range_mm"});
    return ConstantForceFraction{adhesion.number("force_fraction", kForceFraction),
                                 adhesion.number("range_mm", kRangeMm) * kMm};
  }
  if (law == "linear_cohesion") {
    adhesion.rejectUnknownKeys({"law", "pull_off_force_n", "pull_off_distance_mm"});
    return LinearCohesion{adhesion.number("pull_off_force_n", kForceN),
                          adhesion.number("pull_off_distance_mm", kRangeMm) * kMm};
  }
  if (law == "jkr_cohesion") {
    adhesion.rejectUnknownKeys({"law", "cohesion_energy_density_j_m3"});
    return JkrCohesion{adhesion.number("cohesion_energy_density_j_m3", kEnergyDensity)};
  }
  if (law == "capillary_bridge") {
    // With moisture the bridges take their water from the granules (bridge_fraction); without,
    // they have a fixed volume. Each form refuses the other's key.
    adhesion.rejectUnknownKeys(
        {"law", "surface_tension_n_m", "contact_angle_deg", "bridge_fraction", "bridge_volume_mm3"});
    const char* other = moist ? "bridge_volume_mm3" : "bridge_fraction";
    if (adhesion.has(other)) {
      adhesion.refuse(other, "is given",
                      moist ? "only for a material without material.moisture_percent (a moist material's "
                              "bridges take adhesion.bridge_fraction of each granule's free water)"
                            : "only with material.moisture_percent (without it a bridge has the fixed "
                              "adhesion.bridge_volume_mm3)");
    }
    CapillaryBridge b{adhesion.number("surface_tension_n_m", kSurfaceTension),
                      moist ? 0.0 : adhesion.number("bridge_volume_mm3", kVolumeMm3) * kMm3,
                      adhesion.number("contact_angle_deg", kContactAngleDeg) * kPi / 180.0};
    if (adhesion.has("bridge_fraction")) b.bridge_fraction = adhesion.number("bridge_fraction", kBridgeFraction);
    return b;
  }
  adhesion.refuse("law", fmt::format("= \"{}\"", messageText(law)), kLawNames);
}

}  // namespace

MaterialSet parseMaterialToml(std::string_view toml_text, const std::string& source) {
  const toml::table root = detail::parseToml(toml_text, source);
  const FieldReader file(root, "", source);
  file.rejectUnknownKeys({"material", "adhesion"});
  const FieldReader material = file.table("material");
  material.rejectUnknownKeys({"name", "description", "density_kg_m3", "young_modulus_pa",
                              "poisson_ratio", "static_friction", "rolling_resistance",
                              "restitution", "moisture_percent", "free_water_fraction"});
  MaterialSet set;
  set.name = material.string("name");
  if (!isIdentifier(set.name)) {
    material.refuse("name", fmt::format("= \"{}\"", messageText(set.name)),
                    "a non-empty name of a-z, 0-9 and _ (it is also a file name)");
  }
  if (material.has("description")) set.description = material.string("description");
  set.density_kg_m3 = material.number("density_kg_m3", kDensity);
  set.young_modulus_pa = material.number("young_modulus_pa", kYoungModulus);
  set.poisson_ratio = material.number("poisson_ratio", kPoissonRatio);
  set.static_friction = material.number("static_friction", kStaticFriction);
  set.rolling_resistance = material.number("rolling_resistance", kRollingResistance);
  set.restitution = material.number("restitution", kRestitution);
  if (material.has("moisture_percent")) {
    set.moisture = Moisture{material.number("moisture_percent", kMoisturePercent),
                            material.number("free_water_fraction", kFreeWaterFraction)};
  } else if (material.has("free_water_fraction")) {
    material.refuse("free_water_fraction", "is given",
                    "only with material.moisture_percent (the share is of the moisture)");
  }
  // A green granule material that declares its moisture and no law bonds by its water.
  if (set.moisture && !file.has("adhesion")) {
    set.adhesion = CapillaryBridge{kWaterSurfaceTension_n_m, 0.0, 0.0};
  } else {
    set.adhesion = readAdhesion(file.table("adhesion"), set.moisture.has_value());
  }
  return set;
}

MaterialSet loadMaterialFile(const std::filesystem::path& path) {
  return parseMaterialToml(detail::readTextFile(path.string()), path.string());
}

MaterialSet loadMaterialByName(std::string_view name, const std::filesystem::path& dir) {
  return loadMaterialFile(findNamedFile(dir, name, "material"));
}

}  // namespace sinterbed::granulation
