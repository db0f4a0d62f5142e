// The within-class size laws against closed forms: log-uniform moments and shares, the
// Rosin-Rammler fit on a table made from a known curve, RR moments against Gamma functions.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "published_base_case.hpp"
#include "sinterbed/granulation/input_error.hpp"
#include "sinterbed/granulation/log_uniform_law.hpp"
#include "sinterbed/granulation/number_log_uniform_law.hpp"
#include "sinterbed/granulation/rosin_rammler_law.hpp"
#include "sinterbed/granulation/size_law_selection.hpp"

namespace sinterbed::granulation {
namespace {

const SizeClass kOneToTwoMm{1e-3, 2e-3, 100.0, false};

TEST(LogUniformLaw, MomentsOfTheOneToTwoMillimetreClass) {
  const LogUniformLaw law;
  // E[1/d] = integral of (1/d) / (d ln 2) from 1 to 2 mm = (1 - 1/2) / ln 2 per mm.
  EXPECT_NEAR(law.massMeanOfInversePower(kOneToTwoMm, 1), 0.5 / std::log(2.0) * 1e3, 1e-9);
  // E[1/d^3] = (1 - 1/8) / (3 ln 2) per mm^3.
  EXPECT_NEAR(law.massMeanOfInversePower(kOneToTwoMm, 3) / 1e9, 0.875 / (3 * std::log(2.0)),
              1e-12);
}

TEST(LogUniformLaw, GeometricMidpointSplitsTheMassInHalf) {
  const LogUniformLaw law;
  EXPECT_NEAR(law.massFractionAbove(kOneToTwoMm, std::sqrt(2.0) * 1e-3), 0.5, 1e-14);
  EXPECT_EQ(law.massFractionAbove(kOneToTwoMm, 0.5e-3), 1.0);
  EXPECT_EQ(law.massFractionAbove(kOneToTwoMm, 3e-3), 0.0);
}

// Draws n diameters from [1, 2] mm; expects all inside and the share below sqrt(2) mm to be p
// within five binomial standard deviations.
void expectSampledShareBelowTheGeometricMidpoint(const WithinClassSizeLaw& law, double p) {
  RandomStream random(42);
  const int n = 100000;
  int below = 0;
  for (int i = 0; i < n; ++i) {
    const double d = law.sampleByNumber(kOneToTwoMm, random);
    ASSERT_GE(d, 1e-3);
    ASSERT_LE(d, 2e-3);
    below += d < std::sqrt(2.0) * 1e-3;
  }
  const double sigma = std::sqrt(p * (1 - p) / n);  // binomial
  EXPECT_NEAR(static_cast<double>(below) / n, p, 5 * sigma);
}

TEST(LogUniformLaw, SampledNumberShareBelowTheMidpointMatchesItsNumberCdf) {
  // Number density ~ d^-4 on [1, 2] mm: P(d < sqrt 2) = (1 - 2^-1.5) / (1 - 2^-3) = 0.7388.
  expectSampledShareBelowTheGeometricMidpoint(LogUniformLaw{},
                                              (1 - std::pow(2.0, -1.5)) / (1 - 0.125));
}

// Numbers uniform in ln d (the DEM's default sampler): number density 1 / (d ln(b/a)), so the
// mass density is 3 d^2 / (b^3 - a^3).
TEST(NumberLogUniformLaw, MomentsOfTheOneToTwoMillimetreClass) {
  const NumberLogUniformLaw law;
  // E_mass[1/d] = integral of d / 7 * 3 from 1 to 2 mm = 3 (4 - 1) / (2 * 7) per mm.
  EXPECT_NEAR(law.massMeanOfInversePower(kOneToTwoMm, 1) / 1e3, 9.0 / 14.0, 1e-12);
  // E_mass[1/d^3] = 3 ln 2 / 7 per mm^3: one over the DEM's number mean of d^3, 7 / (3 ln 2).
  EXPECT_NEAR(law.massMeanOfInversePower(kOneToTwoMm, 3) / 1e9, 3 * std::log(2.0) / 7, 1e-12);
}

TEST(NumberLogUniformLaw, MassAboveACutGoesAsTheCubesOfTheSizes) {
  const NumberLogUniformLaw law;
  // Class [2, 4.75] mm cut at 3 mm: (4.75^3 - 3^3) / (4.75^3 - 2^3) = 0.8084 of its mass stays
  // (the mass-log-uniform law keeps ln(4.75/3) / ln(4.75/2) = 0.5313).
  const SizeClass c{2e-3, 4.75e-3, 39.64, false};
  const double by_hand = (4.75 * 4.75 * 4.75 - 27.0) / (4.75 * 4.75 * 4.75 - 8.0);
  EXPECT_NEAR(law.massFractionAbove(c, 3e-3), by_hand, 1e-12);
  EXPECT_NEAR(law.massFractionAbove(c, 3e-3), 0.8084, 5e-5);
  EXPECT_EQ(law.massFractionAbove(c, 1e-3), 1.0);
  EXPECT_EQ(law.massFractionAbove(c, 5e-3), 0.0);
}

TEST(NumberLogUniformLaw, SampledNumberShareBelowTheGeometricMidpointIsOneHalf) {
  expectSampledShareBelowTheGeometricMidpoint(NumberLogUniformLaw{}, 0.5);
}

// A sieve table made from F(d) = 1 - exp(-(d/d63)^n); top size far enough out that the mass
// above it (exp(-36)) is nothing.
SizeDistribution tableFromRosinRammler(double n, double d63_mm) {
  const auto passing = [&](double d_mm) { return -std::expm1(-std::pow(d_mm / d63_mm, n)); };
  SieveTable t;
  t.name = "rosin_rammler_n2";
  t.top_size_m = 30e-3;
  const std::vector<double> apertures_mm = {4.75, 2.0, 1.0, 0.5, 0.25};
  double upper_passing = 1.0;
  for (double a : apertures_mm) {
    t.apertures_m.push_back(a * 1e-3);
    t.retained_mass_percent.push_back(100 * (upper_passing - passing(a)));
    upper_passing = passing(a);
  }
  t.pan_mass_percent = 100 * upper_passing;
  t.pan_lower_size_m = 0.125e-3;
  return SizeDistribution::fromSieveTable(t);
}

TEST(RosinRammlerLaw, FitRecoversTheCurveATableWasMadeFrom) {
  const RosinRammlerLaw fit = fitRosinRammler(tableFromRosinRammler(2.0, 5.0));
  EXPECT_NEAR(fit.uniformity(), 2.0, 1e-9);
  EXPECT_NEAR(fit.characteristicSize_m(), 5.0e-3, 1e-12);
}

TEST(RosinRammlerLaw, InverseMomentsOverTheWholeCurveAreGammaFunctions) {
  // Over (0, inf): E_mass[d^-p] = Gamma(1 - p/n) / d63^p.
  const double d63 = 4e-3;
  const SizeClass everything{d63 * 1e-5, d63 * 10, 100.0, false};
  const RosinRammlerLaw n3(3.0, d63);
  EXPECT_NEAR(n3.massMeanOfInversePower(everything, 1) * d63, std::tgamma(1 - 1.0 / 3.0), 1e-4);
  const RosinRammlerLaw n4(4.0, d63);
  EXPECT_NEAR(n4.massMeanOfInversePower(everything, 3) * std::pow(d63, 3),
              std::tgamma(1 - 3.0 / 4.0), 1e-3);
}

TEST(RosinRammlerLaw, ShareAboveACutIsTheCurvesRetainedDifference) {
  const RosinRammlerLaw law(2.0, 5e-3);
  const auto retained = [](double d_mm) { return std::exp(-std::pow(d_mm / 5.0, 2.0)); };
  const double expected = (retained(1.5) - retained(2.0)) / (retained(1.0) - retained(2.0));
  EXPECT_NEAR(law.massFractionAbove(kOneToTwoMm, 1.5e-3), expected, 1e-14);
}

TEST(RosinRammlerLaw, SampledMassShareAboveACutMatchesTheCurve) {
  // Mass-weight sampled-by-number particles (d^3) and compare with the curve's share.
  const RosinRammlerLaw law(1.2, 0.8e-3);
  const SizeClass wide{0.25e-3, 4e-3, 100.0, false};
  const double cut = 1e-3;
  RandomStream random(7);
  double above = 0.0, total = 0.0;
  for (int i = 0; i < 200000; ++i) {
    const double d = law.sampleByNumber(wide, random);
    total += d * d * d;
    if (d > cut) above += d * d * d;
  }
  const auto retained = [](double d_mm) { return std::exp(-std::pow(d_mm / 0.8, 1.2)); };
  const double expected = (retained(1.0) - retained(4.0)) / (retained(0.25) - retained(4.0));
  // The mass-weighted share from 2e5 particles of a 16:1 size range scatters by ~0.003.
  EXPECT_NEAR(above / total, expected, 0.015);
}

TEST(RosinRammlerLaw, BaseCaseFitPassesCloseToTheTabledPoints) {
  // Not a check of the fit's optimum, only that it describes the base case: cumulative passing
  // 49.0 % at 4.75 mm and 9.4 % at 2 mm (renormalised table).
  const RosinRammlerLaw fit = fitRosinRammler(test::publishedBaseCaseDistribution());
  EXPECT_NEAR(fit.cumulativePassing(4.75e-3), 49.00 / 99.98, 0.08);
  EXPECT_NEAR(fit.cumulativePassing(2.0e-3), 9.34 / 99.98, 0.05);
}

TEST(RosinRammlerLaw, BadParametersAreRefused) {
  EXPECT_THROW(RosinRammlerLaw(0.0, 1e-3), InputError);
  EXPECT_THROW(RosinRammlerLaw(2.0, -1e-3), InputError);
}

TEST(WithinClassLawSelection, LogUniformIsTheDefaultAndUnknownNamesAreRefused) {
  const SizeDistribution d = test::publishedBaseCaseDistribution();
  EXPECT_EQ(makeWithinClassLaw(kDefaultWithinClassLaw, d)->name(), LogUniformLaw{}.name());
  EXPECT_EQ(makeWithinClassLaw("rosin-rammler", d)->name(), "rosin-rammler");
  EXPECT_EQ(makeWithinClassLaw("number-log-uniform", d)->name(), "number-log-uniform");
  try {
    makeWithinClassLaw("normal", d);
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("allowed log-uniform (default), number-log-uniform, rosin-rammler"),
              std::string::npos);
  }
}

}  // namespace
}  // namespace sinterbed::granulation
