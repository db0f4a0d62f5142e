#pragma once
// The adhesion laws a granule material set can carry, as parameters only (the forces are
// evaluated in dem/contact/). SI units.

#include <string_view>
#include <variant>

namespace sinterbed::granulation {

struct NoAdhesion {};

// The pot-grate study (Rocky's adhesive model): F = f_adh min(m_i, m_j) g while the separation
// is within range_m.
struct ConstantForceFraction {
  double force_fraction = 0.0;  // f_adh, dimensionless
  double range_m = 0.0;         // delta_adh
};

// The upscaling study (PFC linear cohesion): pull-off force F0 reached at contact, falling
// linearly to 0 at separation D0. Particle-particle values; against a wall see againstWall().
struct LinearCohesion {
  double pull_off_force_n = 0.0;   // F0
  double pull_off_distance_m = 0.0;  // D0
  // The same study's particle-wall values: F0_pw = 2 F0, D0_pw = 0.8 D0.
  LinearCohesion againstWall() const { return {2.0 * pull_off_force_n, 0.8 * pull_off_distance_m}; }
};

// The impact-plate study's simplified JKR (particle-wall): F = Fn + Omega A_contact,
// A_contact = pi (Rp^2 - R^2).
struct JkrCohesion {
  double cohesion_energy_density_j_m3 = 0.0;  // Omega
};

// The impact-plate study's liquid bridge (Soulie et al. 2006):
// F = pi sigma sqrt(R1 R2) [c + exp(a D / R2 + b)], a, b, c functions of V / R2^3 and theta;
// against a wall the sphere-plate form of Rabinovich et al. (2005) (docs/theory).
// Either a fixed bridge volume (bridge_volume_m3 > 0, a material without moisture), or, for a
// material that declares its moisture, bridges that take bridge_fraction of each granule's
// free water when they form (bridge_volume_m3 = 0).
struct CapillaryBridge {
  double surface_tension_n_m = 0.0;  // sigma
  double bridge_volume_m3 = 0.0;     // V; 0: from the moisture
  double contact_angle_rad = 0.0;    // theta
  double bridge_fraction = 0.1;      // share of each granule's free water a forming bridge takes
};

// Water at room temperature (25 C): the liquid of the moisture's bridges unless a material says
// otherwise (a calibrated or coarse-grained value is the material's to give).
inline constexpr double kWaterSurfaceTension_n_m = 0.072;
inline constexpr double kWaterDensity_kg_m3 = 997.0;

using AdhesionLaw =
    std::variant<NoAdhesion, ConstantForceFraction, LinearCohesion, JkrCohesion, CapillaryBridge>;

// The material-file name of the law held: "none", "constant_force_fraction", "linear_cohesion",
// "jkr_cohesion", "capillary_bridge".
std::string_view adhesionLawName(const AdhesionLaw& law);

}  // namespace sinterbed::granulation
