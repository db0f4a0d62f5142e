// The blend and material files' fields: key, unit, range and meaning, once each. Lengths are
// written in mm (volumes mm3, angles degrees) and are SI in the structures.
#include "sinterbed/granulation/file_fields.hpp"

#include "file_fields_detail.hpp"

namespace sinterbed::granulation {
namespace detail {
namespace {

namespace unit = config::unit;
using config::Range;
using config::Unit;

constexpr double kPi = 3.14159265358979323846;
constexpr Unit kMassPercent{"mass %", 1.0};

bool isIdentifier(const std::string& name) {
  if (name.empty()) return false;
  for (char c : name) {
    if (!((c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') || c == '_')) return false;
  }
  return true;
}
constexpr Unit kKgPerM3{"kg/m3", 1.0};
constexpr Unit kPercent{"%", 1.0};
constexpr Unit kNewton{"N", 1.0};
constexpr Unit kJoulePerM3{"J/m3", 1.0};
constexpr Unit kNewtonPerM{"N/m", 1.0};
constexpr Unit kCubicMm{"mm3", 1e-9};
constexpr Unit kDegree{"degrees", kPi / 180.0};

// Per-field ranges; order, sums and the pan bound are the table's own (validateSieveTable).
const Range kSizeMm{kMinSieveSize_m * 1e3, kMaxSieveSize_m * 1e3};
const Range kPercentRange{0.0, 100.0};

config::FieldTable<SieveTable> makeBlend() {
  config::FieldTable<SieveTable> t("blend", "a sieve table of granule sizes");
  t.text("name", &SieveTable::name, "", "a non-empty string", "the blend's name").required();
  t.text("description", &SieveTable::description, "", "a non-empty string", "what the blend is", "none");
  t.number("top_size_mm", &SieveTable::top_size_m, unit::millimetre, kSizeMm, 0.0,
           "the largest granule size (every granule passes it)").required();
  t.numbers("apertures_mm", &SieveTable::apertures_m, unit::millimetre, kSizeMm,
            "the sieve apertures, coarsest first, all below the top size").required();
  t.numbers("retained_mass_percent", &SieveTable::retained_mass_percent, kMassPercent, kPercentRange,
            "mass retained on each aperture; with the pan they sum to 100 +- 0.5").required();
  t.number("pan_mass_percent", &SieveTable::pan_mass_percent, kMassPercent, kPercentRange, 0.0,
           "mass through the finest aperture").required();
  t.number("pan_lower_size_mm", &SieveTable::pan_lower_size_m, unit::millimetre, kSizeMm, 0.0,
           "the smallest size in the pan, below the finest aperture (sieving does not measure it; "
           "every class-mean convention needs it)").required();
  return t;
}

// The ranges are what the models can take, with room for calibration, not what is typical:
// density from 1 kg/m3 (a granule lighter than air does not pour; the DEM's own lower bound) up
// to osmium's 22,590 kg/m3; Young's modulus from 1 kPa (softer than any gel; the DEM's lower
// bound) to 1 TPa (diamond); Poisson below 0.5 (incompressible breaks Hertz); restitution above
// 0 (the damping uses ln e). Moisture on the wet basis: green sinter blends hold 5-9 %; above
// 50 % water by mass a "granule" is a slurry.
config::FieldTable<MaterialFields> makeMaterial() {
  config::FieldTable<MaterialFields> t("material", "a granule or bead material's contact properties");
  t.text("name", &MaterialSet::name, "", "a non-empty name of a-z, 0-9 and _ (it is also a file name)",
         "the material's name", "", isIdentifier).required();
  t.text("description", &MaterialSet::description, "", "a non-empty string", "what the material is", "none");
  t.number("density_kg_m3", &MaterialSet::density_kg_m3, kKgPerM3, Range{1.0, 25000.0}, 0.0,
           "particle (not bulk) density").required();
  t.number("young_modulus_pa", &MaterialSet::young_modulus_pa, unit::pascal, Range{1e3, 1e12}, 0.0,
           "Young's modulus of the granule").required();
  t.number("poisson_ratio", &MaterialSet::poisson_ratio, unit::none, Range{0.0, 0.5, false, true}, 0.0,
           "Poisson's ratio").required();
  t.number("static_friction", &MaterialSet::static_friction, unit::none, Range{0.0, 5.0}, 0.0,
           "Coulomb friction coefficient, particle-particle").required();
  t.number("rolling_resistance", &MaterialSet::rolling_resistance, unit::none, Range{0.0, 1.0}, 0.0,
           "rolling resistance coefficient (0: none)").required();
  t.number("restitution", &MaterialSet::restitution, unit::none, Range{0.0, 1.0, true, false}, 0.0,
           "normal coefficient of restitution").required();
  t.number("moisture_percent", &MaterialFields::moisture_percent, kPercent, Range{0.0, 50.0, true, true}, "dry",
           "the blend's measured moisture, water mass over wet granule mass; a material that declares it "
           "and no [adhesion] bonds by capillary bridges of water");
  t.number("free_water_fraction", &MaterialFields::free_water_fraction, unit::none, Range{0.0, 1.0},
           "required with moisture_percent",
           "the share of the moisture on the granule surfaces, which forms the bridges (the rest is held "
           "inside the granule)");
  return t;
}

// Cohesion bounded far above what moist granules show (mN forces, 1e5 J/m3), so that 1e300 is
// refused: a pull-off force of 1 kN, an energy density of 1 GPa (the strength of steel), a surface
// tension of 5 N/m (molten iron's is 1.9; a liquid has one above 0), a bridge of 1000 mm3 (a 12 mm
// granule's volume). A bridge takes at most half of each granule's free water (the DEM's own
// bound): a granule touches several neighbours at once.
const Range kRangeMm{0.0, 100.0, true, false};

config::FieldTable<ConstantForceFraction> makeForceFraction() {
  config::FieldTable<ConstantForceFraction> t("adhesion", "law = \"constant_force_fraction\"");
  t.number("force_fraction", &ConstantForceFraction::force_fraction, unit::none, Range{0.0, 1.0}, 0.0,
           "the adhesion force over the smaller particle's weight, F = f m_min g").required();
  t.number("range_mm", &ConstantForceFraction::range_m, unit::millimetre, kRangeMm, 0.0,
           "the gap across which the adhesion acts").required();
  return t;
}

config::FieldTable<LinearCohesion> makeLinearCohesion() {
  config::FieldTable<LinearCohesion> t("adhesion", "law = \"linear_cohesion\"");
  t.number("pull_off_force_n", &LinearCohesion::pull_off_force_n, kNewton, Range{0.0, 1e3}, 0.0,
           "the pull-off force at contact").required();
  t.number("pull_off_distance_mm", &LinearCohesion::pull_off_distance_m, unit::millimetre, kRangeMm, 0.0,
           "the gap at which the force has fallen to zero").required();
  return t;
}

config::FieldTable<JkrCohesion> makeJkrCohesion() {
  config::FieldTable<JkrCohesion> t("adhesion", "law = \"jkr_cohesion\"");
  t.number("cohesion_energy_density_j_m3", &JkrCohesion::cohesion_energy_density_j_m3, kJoulePerM3,
           Range{0.0, 1e9}, 0.0, "the cohesion energy density of the simplified JKR law").required();
  return t;
}

config::FieldTable<CapillaryBridge> makeCapillaryBridge() {
  config::FieldTable<CapillaryBridge> t("adhesion", "law = \"capillary_bridge\"");
  t.number("surface_tension_n_m", &CapillaryBridge::surface_tension_n_m, kNewtonPerM, Range{0.0, 5.0, true, false},
           0.0, "the liquid's surface tension (water: 0.072 N/m)").required();
  t.number("contact_angle_deg", &CapillaryBridge::contact_angle_rad, kDegree, Range{0.0, 90.0, false, true}, 0.0,
           "the liquid's contact angle on the granule").required();
  t.number("bridge_volume_mm3", &CapillaryBridge::bridge_volume_m3, kCubicMm, Range{0.0, 1e3, true, false}, 0.0,
           "a bridge's fixed volume: required for a material without moisture_percent, refused with it");
  t.number("bridge_fraction", &CapillaryBridge::bridge_fraction, unit::none, Range{0.0, 0.5, true, false}, 0.1,
           "the share of each granule's free water a forming bridge takes (a moist material only)");
  return t;
}

}  // namespace

const config::FieldTable<SieveTable>& blendTable() {
  static const auto t = makeBlend();
  return t;
}
const config::FieldTable<MaterialFields>& materialTable() {
  static const auto t = makeMaterial();
  return t;
}
const config::FieldTable<ConstantForceFraction>& forceFractionTable() {
  static const auto t = makeForceFraction();
  return t;
}
const config::FieldTable<LinearCohesion>& linearCohesionTable() {
  static const auto t = makeLinearCohesion();
  return t;
}
const config::FieldTable<JkrCohesion>& jkrCohesionTable() {
  static const auto t = makeJkrCohesion();
  return t;
}
const config::FieldTable<CapillaryBridge>& capillaryBridgeTable() {
  static const auto t = makeCapillaryBridge();
  return t;
}

}  // namespace detail

std::vector<FileTableDoc> blendFileDocs() { return {{"[blend]", detail::blendTable().docs()}}; }

std::vector<FileTableDoc> materialFileDocs() {
  const auto law = [](const auto& table) { return FileTableDoc{"[adhesion] " + table.doc(), table.docs()}; };
  return {{"[material]", detail::materialTable().docs()},
          law(detail::forceFractionTable()),
          law(detail::linearCohesionTable()),
          law(detail::jkrCohesionTable()),
          law(detail::capillaryBridgeTable())};
}

}  // namespace sinterbed::granulation
