// Coarse graining: each scaled adhesion law, put into its published force formula at the
// scaled geometry, gives alpha^k times the force (k = 2 bulk stress, 3 Bond number), and the
// count drops by alpha^3.

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "published_base_case.hpp"
#include "sinterbed/granulation/coarse_graining.hpp"
#include "sinterbed/granulation/diameter_sampler.hpp"
#include "sinterbed/granulation/input_error.hpp"
#include "sinterbed/granulation/log_uniform_law.hpp"
#include "sinterbed/granulation/number_fractions.hpp"
#include "sinterbed/granulation/sauter_mean.hpp"
#include "sinterbed/granulation/truncation.hpp"

namespace sinterbed::granulation {
namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kG = 9.81;

// The published force laws, written here from published-data.md, for equal spheres of radius R.

// Pot-grate study: F = f_adh min(m_i, m_j) g.
double forceFractionForce(const ConstantForceFraction& law, double rho, double radius) {
  return law.force_fraction * rho * 4.0 / 3.0 * kPi * std::pow(radius, 3) * kG;
}

// Impact-plate study, particle-wall JKR: Omega pi (Rp^2 - R^2), R = Rp - overlap.
double jkrForce(const JkrCohesion& law, double radius, double overlap) {
  return law.cohesion_energy_density_j_m3 * kPi *
         (radius * radius - std::pow(radius - overlap, 2));
}

// Soulie et al. (2006), as the impact-plate study writes it.
double capillaryForce(const CapillaryBridge& law, double r1, double r2, double separation) {
  const double v = law.bridge_volume_m3 / std::pow(r2, 3);
  const double theta = law.contact_angle_rad;
  const double a = -1.1 * std::pow(v, -0.53);
  const double b = (-0.148 * std::log(v) - 0.96) * theta * theta - 0.0082 * std::log(v) + 0.48;
  const double c = 0.0018 * std::log(v) + 0.078;
  return kPi * law.surface_tension_n_m * std::sqrt(r1 * r2) *
         (c + std::exp(a * separation / r2 + b));
}

// Hertz, equal spheres: F = 4/3 E* sqrt(R*) delta^1.5, E* = E / (2 (1 - nu^2)), R* = R / 2.
double hertzForce(const MaterialSet& m, double radius, double overlap) {
  const double e_star = m.young_modulus_pa / (2 * (1 - m.poisson_ratio * m.poisson_ratio));
  return 4.0 / 3.0 * e_star * std::sqrt(radius / 2) * std::pow(overlap, 1.5);
}

MaterialSet withAdhesion(AdhesionLaw adhesion) {
  MaterialSet m;
  m.name = "test";
  m.density_kg_m3 = 2000;
  m.young_modulus_pa = 1.05e5;
  m.poisson_ratio = 0.25;
  m.static_friction = 1.0;
  m.rolling_resistance = 0.15;
  m.restitution = 0.1;
  m.adhesion = adhesion;
  return m;
}

struct Case {
  CohesionSimilarity similarity;
  double k;
  double alpha;
};

class CoarseGrainingForces : public ::testing::TestWithParam<Case> {};

TEST_P(CoarseGrainingForces, ConstantForceFractionForceScalesAsAlphaToTheK) {
  const auto [similarity, k, alpha] = GetParam();
  const MaterialSet fine = withAdhesion(ConstantForceFraction{0.1, 0.1e-3});
  const MaterialSet coarse = coarseGrain(fine, alpha, similarity);
  const auto& f = std::get<ConstantForceFraction>(fine.adhesion);
  const auto& c = std::get<ConstantForceFraction>(coarse.adhesion);
  const double r = 2e-3;
  EXPECT_NEAR(forceFractionForce(c, coarse.density_kg_m3, alpha * r) /
                  forceFractionForce(f, fine.density_kg_m3, r),
              std::pow(alpha, k), 1e-12 * std::pow(alpha, k));
  EXPECT_NEAR(c.range_m, alpha * f.range_m, 1e-18);
}

TEST_P(CoarseGrainingForces, LinearCohesionPullOffForceScalesAsAlphaToTheK) {
  const auto [similarity, k, alpha] = GetParam();
  // The upscaling study's fine-sand example: F0 = 9.5 mN, D0 = 1.4 mm.
  const MaterialSet fine = withAdhesion(LinearCohesion{9.5e-3, 1.4e-3});
  const MaterialSet coarse = coarseGrain(fine, alpha, similarity);
  const auto& c = std::get<LinearCohesion>(coarse.adhesion);
  EXPECT_NEAR(c.pull_off_force_n / 9.5e-3, std::pow(alpha, k), 1e-12 * std::pow(alpha, k));
  EXPECT_NEAR(c.pull_off_distance_m / 1.4e-3, alpha, 1e-12 * alpha);
}

TEST_P(CoarseGrainingForces, JkrCohesionForceScalesAsAlphaToTheK) {
  const auto [similarity, k, alpha] = GetParam();
  const MaterialSet fine = withAdhesion(JkrCohesion{1.0e5});
  const MaterialSet coarse = coarseGrain(fine, alpha, similarity);
  const auto& c = std::get<JkrCohesion>(coarse.adhesion);
  const double r = 2e-3, overlap = 0.02e-3;
  EXPECT_NEAR(jkrForce(c, alpha * r, alpha * overlap) /
                  jkrForce(std::get<JkrCohesion>(fine.adhesion), r, overlap),
              std::pow(alpha, k), 1e-9 * std::pow(alpha, k));
}

TEST_P(CoarseGrainingForces, CapillaryBridgeForceScalesAsAlphaToTheK) {
  const auto [similarity, k, alpha] = GetParam();
  const CapillaryBridge fine_law{0.072, 0.05e-9, 20.0 * kPi / 180};
  const MaterialSet fine = withAdhesion(fine_law);
  const MaterialSet coarse = coarseGrain(fine, alpha, similarity);
  const auto& c = std::get<CapillaryBridge>(coarse.adhesion);
  const double r1 = 1.5e-3, r2 = 2e-3, gap = 0.05e-3;
  EXPECT_NEAR(capillaryForce(c, alpha * r1, alpha * r2, alpha * gap) /
                  capillaryForce(fine_law, r1, r2, gap),
              std::pow(alpha, k), 1e-9 * std::pow(alpha, k));
  EXPECT_DOUBLE_EQ(c.contact_angle_rad, fine_law.contact_angle_rad);
}

// Sphere against a plate (Rabinovich et al. 2005): immersion height d from V = pi R (d^2 + 2 D d),
// F = 4 pi R sigma cos(theta) d / (D + d).
double spherePlateForce(double sigma, double theta, double volume, double radius, double separation) {
  const double d = -separation + std::sqrt(separation * separation + volume / (kPi * radius));
  return 4 * kPi * radius * sigma * std::cos(theta) * d / (separation + d);
}

// A moist material: the moisture is intensive and stays, so the free water is the same share of
// a coarse granule's volume, a bridge taking the same share of it holds alpha^3 the volume, and
// with the scaled surface tension the pull (pair and wall) scales as alpha^k.
TEST_P(CoarseGrainingForces, MoistureStaysAndItsBridgesPullAsAlphaToTheK) {
  const auto [similarity, k, alpha] = GetParam();
  CapillaryBridge law{0.072, 0.0, 10.0 * kPi / 180};
  law.bridge_fraction = 0.2;
  MaterialSet fine = withAdhesion(law);
  fine.moisture = Moisture{5.5, 0.1};
  const MaterialSet coarse = coarseGrain(fine, alpha, similarity);
  ASSERT_TRUE(coarse.moisture.has_value());
  EXPECT_DOUBLE_EQ(coarse.moisture->moisture_percent, 5.5);
  EXPECT_DOUBLE_EQ(coarse.moisture->free_water_fraction, 0.1);
  EXPECT_DOUBLE_EQ(freeLiquidFraction(coarse), freeLiquidFraction(fine));
  const auto& c = std::get<CapillaryBridge>(coarse.adhesion);
  EXPECT_DOUBLE_EQ(c.bridge_fraction, 0.2);
  EXPECT_DOUBLE_EQ(c.bridge_volume_m3, 0.0);
  // one bridge between two granules of radii r1, r2: bridge_fraction of each one's free water
  const double r1 = 1.5e-3, r2 = 2e-3, gap = 0.03e-3;
  auto bridge = [&](const MaterialSet& m, double a) {
    return 0.2 * freeLiquidFraction(m) * 4.0 / 3.0 * kPi * (std::pow(a * r1, 3) + std::pow(a * r2, 3));
  };
  CapillaryBridge fineFixed = law, coarseFixed = c;
  fineFixed.bridge_volume_m3 = bridge(fine, 1.0);
  coarseFixed.bridge_volume_m3 = bridge(coarse, alpha);
  EXPECT_NEAR(coarseFixed.bridge_volume_m3 / fineFixed.bridge_volume_m3, std::pow(alpha, 3), 1e-9 * std::pow(alpha, 3));
  EXPECT_NEAR(capillaryForce(coarseFixed, alpha * r1, alpha * r2, alpha * gap) / capillaryForce(fineFixed, r1, r2, gap),
              std::pow(alpha, k), 1e-9 * std::pow(alpha, k));
  const double wallFine = spherePlateForce(law.surface_tension_n_m, law.contact_angle_rad, 0.5 * fineFixed.bridge_volume_m3, r1, gap);
  const double wallCoarse = spherePlateForce(c.surface_tension_n_m, c.contact_angle_rad, 0.5 * coarseFixed.bridge_volume_m3,
                                             alpha * r1, alpha * gap);
  EXPECT_NEAR(wallCoarse / wallFine, std::pow(alpha, k), 1e-9 * std::pow(alpha, k));
}

TEST_P(CoarseGrainingForces, HertzContactForceAtTheSameRelativeOverlapScalesAsAlphaToTheK) {
  const auto [similarity, k, alpha] = GetParam();
  const MaterialSet fine = withAdhesion(NoAdhesion{});
  const MaterialSet coarse = coarseGrain(fine, alpha, similarity);
  const double r = 2e-3, overlap = 0.01e-3;
  EXPECT_NEAR(hertzForce(coarse, alpha * r, alpha * overlap) / hertzForce(fine, r, overlap),
              std::pow(alpha, k), 1e-9 * std::pow(alpha, k));
}

TEST_P(CoarseGrainingForces, DimensionlessPropertiesAndDensityAreUnchanged) {
  const auto [similarity, k, alpha] = GetParam();
  (void)k;
  const MaterialSet fine = withAdhesion(NoAdhesion{});
  const MaterialSet coarse = coarseGrain(fine, alpha, similarity);
  EXPECT_EQ(coarse.density_kg_m3, fine.density_kg_m3);
  EXPECT_EQ(coarse.poisson_ratio, fine.poisson_ratio);
  EXPECT_EQ(coarse.static_friction, fine.static_friction);
  EXPECT_EQ(coarse.rolling_resistance, fine.rolling_resistance);
  EXPECT_EQ(coarse.restitution, fine.restitution);
  EXPECT_DOUBLE_EQ(coarse.coarse_graining_factor, alpha);
}

INSTANTIATE_TEST_SUITE_P(BothSimilarities, CoarseGrainingForces,
                         ::testing::Values(Case{CohesionSimilarity::BulkStress, 2, 2.0},
                                           Case{CohesionSimilarity::BulkStress, 2, 3.7},
                                           Case{CohesionSimilarity::BulkStress, 2, 0.5},
                                           Case{CohesionSimilarity::BondNumber, 3, 2.0},
                                           Case{CohesionSimilarity::BondNumber, 3, 3.7}),
                         [](const ::testing::TestParamInfo<Case>& info) {
                           return std::string(info.param.k == 2 ? "BulkStress" : "BondNumber") +
                                  "_case" + std::to_string(info.index);
                         });

TEST(CoarseGraining, BondNumberSimilarityKeepsTheForceFractionAndBulkStressDividesIt) {
  const MaterialSet fine = withAdhesion(ConstantForceFraction{0.1, 0.1e-3});
  EXPECT_DOUBLE_EQ(std::get<ConstantForceFraction>(
                       coarseGrain(fine, 2.0, CohesionSimilarity::BondNumber).adhesion)
                       .force_fraction,
                   0.1);
  EXPECT_DOUBLE_EQ(std::get<ConstantForceFraction>(coarseGrain(fine, 2.0).adhesion).force_fraction,
                   0.05);
  EXPECT_EQ(coarseGrain(fine, 2.0).young_modulus_pa, fine.young_modulus_pa);  // default: stress
}

TEST(CoarseGraining, ScalingTwiceComposes) {
  const MaterialSet fine = withAdhesion(CapillaryBridge{0.072, 0.05e-9, 0.3});
  for (auto s : {CohesionSimilarity::BulkStress, CohesionSimilarity::BondNumber}) {
    const MaterialSet twice = coarseGrain(coarseGrain(fine, 2.0, s), 3.0, s);
    const MaterialSet once = coarseGrain(fine, 6.0, s);
    EXPECT_NEAR(twice.young_modulus_pa / once.young_modulus_pa, 1.0, 1e-14);
    const auto& a = std::get<CapillaryBridge>(twice.adhesion);
    const auto& b = std::get<CapillaryBridge>(once.adhesion);
    EXPECT_NEAR(a.surface_tension_n_m / b.surface_tension_n_m, 1.0, 1e-14);
    EXPECT_NEAR(a.bridge_volume_m3 / b.bridge_volume_m3, 1.0, 1e-14);
    EXPECT_DOUBLE_EQ(twice.coarse_graining_factor, 6.0);
  }
}

TEST(CoarseGraining, BadFactorsAreRefused) {
  const MaterialSet m = withAdhesion(NoAdhesion{});
  for (double alpha : {0.0, -2.0, std::numeric_limits<double>::infinity(), std::nan("")}) {
    EXPECT_THROW(coarseGrain(m, alpha), InputError) << alpha;
    EXPECT_THROW(coarseGrain(test::publishedBaseCaseDistribution(), alpha), InputError) << alpha;
  }
}

TEST(CoarseGraining, DistributionSizesAndSauterMeanScaleByAlpha) {
  const SizeDistribution coarse = coarseGrain(test::publishedBaseCaseDistribution(), 2.0);
  EXPECT_DOUBLE_EQ(coarse.topSize_m(), 20e-3);
  EXPECT_DOUBLE_EQ(coarse.bottomSize_m(), 0.25e-3);
  const double by_hand = 2 * 99.98 / (51.00 / 7.375 + 39.64 / 3.375 + 7.85 / 1.5 + 1.23 / 0.75 +
                                      0.18 / 0.375 + 0.08 / 0.1875);
  EXPECT_NEAR(sauterMeanByClassMeans(coarse).diameter_m * 1e3, by_hand, 1e-12);
}

TEST(CoarseGraining, ParticleCountForTheSameMassFallsByAlphaCubed) {
  const LogUniformLaw law;
  const SizeDistribution t = truncateBelow(test::publishedBaseCaseDistribution(), 0.5e-3, law);
  for (double alpha : {1.5, 2.0, 3.0}) {
    const double ratio = particlesPerKilogram(t, law, 2000) /
                         particlesPerKilogram(coarseGrain(t, alpha), law, 2000);
    EXPECT_NEAR(ratio, std::pow(alpha, 3), 1e-9 * std::pow(alpha, 3)) << alpha;
  }
  // Sampled: 1 kg of the truncated base case, ~90,000 granules fine, ~11,000 at alpha 2.
  const double fine_count = sampleDiametersByMass(t, law, 1.0, 2000, 1).size();
  const double coarse_count = sampleDiametersByMass(coarseGrain(t, 2.0), law, 1.0, 2000, 1).size();
  // The ratio scatters by 0.66 % (sd over 40 seeds): 3 % is 4.5 sd.
  EXPECT_NEAR(fine_count / coarse_count, 8.0, 8.0 * 0.03);
}

TEST(CoarseGraining, UpscalingStudysFourDiameterRule) {
  // 70 mm column, 3.78 mm Sauter mean: 70 / (4 x 3.78) = 4.63.
  EXPECT_NEAR(maxCoarseGrainingFactor(70e-3, 3.78e-3), 70.0 / (4 * 3.78), 1e-12);
  EXPECT_THROW(maxCoarseGrainingFactor(0.0, 3.78e-3), InputError);
}

}  // namespace
}  // namespace sinterbed::granulation
