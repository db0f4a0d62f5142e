// The Sauter mean as the pot-grate study computes it, d = 100 / sum(x_i / d_i) with x_i over the
// table's own total (the base case sums to 99.98), and which
// class-mean convention and pan lower size reproduce its published 3.78 mm for the base case.
// Expected values are the relation evaluated by hand on the published table, written out.

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "published_base_case.hpp"
#include "sinterbed/granulation/class_mean.hpp"
#include "sinterbed/granulation/input_error.hpp"
#include "sinterbed/granulation/log_uniform_law.hpp"
#include "sinterbed/granulation/sauter_mean.hpp"

namespace sinterbed::granulation {
namespace {

constexpr double kPublishedSauterMeanMm = 3.78;
// "Reproduces" = rounds to the published two decimals.
constexpr double kRoundingHalfStepMm = 0.005;

double sauterMm(double pan_lower_mm, ClassMeanConvention convention) {
  return sauterMeanByClassMeans(test::publishedBaseCaseDistribution(pan_lower_mm), convention)
             .diameter_m * 1e3;
}

TEST(SauterMean, ArithmeticClassMeansWithPanFromHalfTheFinestApertureGivePublished378) {
  // Class means (mm): (10+4.75)/2, (4.75+2)/2, (2+1)/2, (1+0.5)/2, (0.5+0.25)/2, (0.25+0.125)/2.
  const double by_hand = 99.98 / (51.00 / 7.375 + 39.64 / 3.375 + 7.85 / 1.5 + 1.23 / 0.75 +
                                  0.18 / 0.375 + 0.08 / 0.1875);  // 3.7813 mm
  const SauterMean s = sauterMeanByClassMeans(test::publishedBaseCaseDistribution(0.125),
                                              ClassMeanConvention::Arithmetic);
  EXPECT_NEAR(s.diameter_m * 1e3, by_hand, 1e-12);
  EXPECT_NEAR(s.diameter_m * 1e3, kPublishedSauterMeanMm, kRoundingHalfStepMm);
}

TEST(SauterMean, ReportsTheConventionAndTheClassMeansItUsed) {
  const SauterMean s = sauterMeanByClassMeans(test::publishedBaseCaseDistribution(0.125));
  EXPECT_EQ(s.convention, ClassMeanConvention::Arithmetic);
  EXPECT_EQ(kPublishedClassMeanConvention, ClassMeanConvention::Arithmetic);
  EXPECT_NE(s.describe().find("arithmetic"), std::string::npos);
  EXPECT_NE(s.describe().find("(lower + upper) / 2"), std::string::npos);
  const double expected_mm[] = {7.375, 3.375, 1.5, 0.75, 0.375, 0.1875};
  ASSERT_EQ(s.class_mean_sizes_m.size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(s.class_mean_sizes_m[i] * 1e3, expected_mm[i], 1e-12) << "class " << i;
  }
}

TEST(SauterMean, PanReachingDownToZeroDoesNotReproduce378) {
  // Down to the smallest size a sieve table takes (a micrometre), as good as zero here: pan
  // class mean (0.25 + 0.001)/2 = 0.1255 mm: 3.7514 mm, which reads 3.75.
  const double by_hand = 99.98 / (51.00 / 7.375 + 39.64 / 3.375 + 7.85 / 1.5 + 1.23 / 0.75 +
                                  0.18 / 0.375 + 0.08 / 0.1255);
  const double d = sauterMm(1e-3, ClassMeanConvention::Arithmetic);
  EXPECT_NEAR(d, by_hand, 1e-6);
  EXPECT_GT(std::abs(d - kPublishedSauterMeanMm), kRoundingHalfStepMm);
}

TEST(SauterMean, PanLowerSizesFromAbout0090To0149mmRoundTo378) {
  EXPECT_NEAR(sauterMm(0.09, ClassMeanConvention::Arithmetic), 3.78, kRoundingHalfStepMm);
  EXPECT_NEAR(sauterMm(0.14, ClassMeanConvention::Arithmetic), 3.78, kRoundingHalfStepMm);
  EXPECT_LT(sauterMm(0.08, ClassMeanConvention::Arithmetic), 3.775);   // 3.7730
  EXPECT_GT(sauterMm(0.15, ClassMeanConvention::Arithmetic), 3.785);   // 3.7851
}

TEST(SauterMean, GeometricClassMeansCannotReproduce378ForAnyPanLowerSize) {
  const double by_hand = 99.98 / (51.00 / std::sqrt(47.5) + 39.64 / std::sqrt(9.5) +
                                  7.85 / std::sqrt(2.0) + 1.23 / std::sqrt(0.5) +
                                  0.18 / std::sqrt(0.125) + 0.08 / std::sqrt(0.03125));
  EXPECT_NEAR(sauterMm(0.125, ClassMeanConvention::Geometric), by_hand, 1e-12);  // 3.5065
  // The pan lower size can only raise the pan's class mean up to 0.25 mm.
  for (double pan = 0.005; pan < 0.25; pan += 0.005) {
    EXPECT_LT(sauterMm(pan, ClassMeanConvention::Geometric), 3.775) << "pan " << pan;
  }
}

TEST(SauterMean, LogarithmicClassMeansCannotReproduce378ForAnyPanLowerSize) {
  const auto logmean = [](double a, double b) { return (b - a) / std::log(b / a); };
  const double by_hand =
      99.98 / (51.00 / logmean(4.75, 10) + 39.64 / logmean(2, 4.75) + 7.85 / logmean(1, 2) +
               1.23 / logmean(0.5, 1) + 0.18 / logmean(0.25, 0.5) + 0.08 / logmean(0.125, 0.25));
  EXPECT_NEAR(sauterMm(0.125, ClassMeanConvention::Logarithmic), by_hand, 1e-12);  // 3.5978
  for (double pan = 0.005; pan < 0.25; pan += 0.005) {
    EXPECT_LT(sauterMm(pan, ClassMeanConvention::Logarithmic), 3.775) << "pan " << pan;
  }
}

TEST(SauterMean, DividesByTheTablesOwnTotalNotByOneHundred) {
  // The base case sums to 99.98: d = sum(x_i) / sum(x_i/d_i) = 3.7813 mm, not 100 / sum(x_i/d_i)
  // = 3.7821 mm.
  const double sum_x_over_d = 51.00 / 7.375 + 39.64 / 3.375 + 7.85 / 1.5 + 1.23 / 0.75 +
                              0.18 / 0.375 + 0.08 / 0.1875;
  const double d = sauterMm(0.125, ClassMeanConvention::Arithmetic);
  EXPECT_NEAR(d, 99.98 / sum_x_over_d, 1e-12);
  EXPECT_GT(std::abs(d - 100.0 / sum_x_over_d), 5e-4);
}

TEST(SauterMean, OneClassHoldingAllTheMassHasItsClassMeanWhateverTheTabledTotal) {
  // One class is monodisperse in its class mean: d32 = (1 + 3) / 2 = 2 mm, whether the table
  // says 100 % or a rounded 99.6 % (100 / 99.6 would make it 2.0080 mm).
  for (double percent : {100.0, 99.6, 100.4}) {
    const SizeDistribution one({{1e-3, 3e-3, percent, false}});
    EXPECT_NEAR(sauterMeanByClassMeans(one, ClassMeanConvention::Arithmetic).diameter_m, 2e-3,
                1e-15)
        << percent << " %";
  }
}

TEST(SauterMean, ATableSummingTo9964HasTheMeanOfItsProportions) {
  // The audit's table: the base case with 51.00 -> 50.8 and 39.64 -> 39.5, summing to 99.64.
  // d32 depends on proportions only: the same table scaled to 100 % has the same mean,
  // 99.64 / sum(x_i / d_i) = 3.7783 mm (100 / sum would give 3.7919 mm, 0.36 % high).
  const std::vector<double> x = {50.8, 39.5, 7.85, 1.23, 0.18, 0.08};
  const std::vector<double> edges_mm = {10, 4.75, 2, 1, 0.5, 0.25, 0.125};
  std::vector<SizeClass> tabled, scaled;
  double sum_x_over_d = 0.0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double lower = edges_mm[i + 1] * 1e-3, upper = edges_mm[i] * 1e-3;
    tabled.push_back({lower, upper, x[i], i + 1 == x.size()});
    scaled.push_back({lower, upper, x[i] * 100.0 / 99.64, i + 1 == x.size()});
    sum_x_over_d += x[i] / (0.5 * (edges_mm[i] + edges_mm[i + 1]));
  }
  const double d_tabled =
      sauterMeanByClassMeans(SizeDistribution(tabled), ClassMeanConvention::Arithmetic).diameter_m;
  const double d_scaled =
      sauterMeanByClassMeans(SizeDistribution(scaled), ClassMeanConvention::Arithmetic).diameter_m;
  EXPECT_NEAR(d_tabled * 1e3, 99.64 / sum_x_over_d, 1e-12);
  EXPECT_NEAR(d_tabled * 1e3, 3.7783, 5e-5);
  EXPECT_NEAR(d_tabled, d_scaled, 1e-15);
}

TEST(SauterMean, OfTheLogUniformLawUsesTheMassMeanOfInverseSize) {
  // Under a log-uniform mass law E_i[1/d] = (1/a - 1/b) / ln(b/a); the Sauter mean of what the
  // sampler draws is 1 / sum(w_i E_i[1/d]) = 3.4175 mm, well below the published 3.78 mm.
  const auto inv = [](double a, double b) { return (1 / a - 1 / b) / std::log(b / a); };
  const double by_hand_mm =
      99.98 / (51.00 * inv(4.75, 10) + 39.64 * inv(2, 4.75) + 7.85 * inv(1, 2) +
               1.23 * inv(0.5, 1) + 0.18 * inv(0.25, 0.5) + 0.08 * inv(0.125, 0.25));
  EXPECT_NEAR(sauterMeanOfLaw(test::publishedBaseCaseDistribution(), LogUniformLaw{}) * 1e3,
              by_hand_mm, 1e-12);
}

TEST(SauterMean, OfASampleIsSumOfCubesOverSumOfSquares) {
  EXPECT_DOUBLE_EQ(sauterMeanOfSample({1e-3, 2e-3}), (1.0 + 8.0) / (1.0 + 4.0) * 1e-3);
}

TEST(SauterMean, ConventionNamesRoundTripAndUnknownNamesAreRefused) {
  for (auto c : {ClassMeanConvention::Arithmetic, ClassMeanConvention::Geometric,
                 ClassMeanConvention::Logarithmic}) {
    EXPECT_EQ(parseClassMeanConvention(conventionName(c)), c);
  }
  try {
    parseClassMeanConvention("harmonic");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("'harmonic': allowed arithmetic"), std::string::npos);
  }
}

}  // namespace
}  // namespace sinterbed::granulation
