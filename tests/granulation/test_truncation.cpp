// Truncation below a cut size with renormalisation, against the pot-grate study's published
// truncated table (0.5 mm cut: 51.14 / 39.75 / 7.88 / 1.23 / 0 / 0).

#include <gtest/gtest.h>

#include <cmath>

#include "published_base_case.hpp"
#include "sinterbed/granulation/input_error.hpp"
#include "sinterbed/granulation/log_uniform_law.hpp"
#include "sinterbed/granulation/number_log_uniform_law.hpp"
#include "sinterbed/granulation/sauter_mean.hpp"
#include "sinterbed/granulation/truncation.hpp"

namespace sinterbed::granulation {
namespace {

const LogUniformLaw kLogUniform;

double roundTo2(double x) { return std::round(x * 100.0) / 100.0; }

TEST(Truncation, At05mmRenormalisesTheFourCoarseClassesOverTheirSum) {
  const SizeDistribution t =
      truncateBelow(test::publishedBaseCaseDistribution(), 0.5e-3, kLogUniform);
  const double kept = 51.00 + 39.64 + 7.85 + 1.23;  // 99.72
  const double expected[] = {51.00 / kept * 100, 39.64 / kept * 100, 7.85 / kept * 100,
                             1.23 / kept * 100, 0.0, 0.0};
  ASSERT_EQ(t.classes().size(), 6u);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(t.classes()[i].mass_percent, expected[i], 1e-12) << "class " << i;
  }
}

TEST(Truncation, MassFractionsSumToOne) {
  for (double cut_mm : {0.25, 0.5, 0.7, 1.0, 3.0}) {
    const SizeDistribution t =
        truncateBelow(test::publishedBaseCaseDistribution(), cut_mm * 1e-3, kLogUniform);
    double sum = 0.0;
    for (double w : t.massFractions()) sum += w;
    EXPECT_NEAR(sum, 1.0, 1e-14) << "cut " << cut_mm;
    EXPECT_NEAR(t.totalMassPercent(), 100.0, 1e-12) << "cut " << cut_mm;
  }
}

TEST(Truncation, PublishedTruncatedTableAgreesWithRenormalisationWithinOneHundredth) {
  const double published[] = {51.14, 39.75, 7.88, 1.23, 0.0, 0.0};
  const SizeDistribution t =
      truncateBelow(test::publishedBaseCaseDistribution(), 0.5e-3, kLogUniform);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(t.classes()[i].mass_percent, published[i], 0.01) << "class " << i;
  }
}

TEST(Truncation, PublishedTruncatedTableIsNotTheRoundedRenormalisationIn1To2mm) {
  // Renormalising gives 7.8720 for +1.00 mm, which rounds to 7.87; the study prints 7.88 (its
  // four values then sum to 100.00, the correctly rounded ones to 99.99). The others match.
  const SizeDistribution t =
      truncateBelow(test::publishedBaseCaseDistribution(), 0.5e-3, kLogUniform);
  EXPECT_DOUBLE_EQ(roundTo2(t.classes()[0].mass_percent), 51.14);
  EXPECT_DOUBLE_EQ(roundTo2(t.classes()[1].mass_percent), 39.75);
  EXPECT_DOUBLE_EQ(roundTo2(t.classes()[2].mass_percent), 7.87);
  EXPECT_DOUBLE_EQ(roundTo2(t.classes()[3].mass_percent), 1.23);
}

TEST(Truncation, TruncatedSauterMeanByArithmeticClassMeans) {
  const double kept = 99.72;
  const double by_hand = 100.0 / (51.00 / kept * 100 / 7.375 + 39.64 / kept * 100 / 3.375 +
                                  7.85 / kept * 100 / 1.5 + 1.23 / kept * 100 / 0.75);  // 3.9054
  const SizeDistribution t =
      truncateBelow(test::publishedBaseCaseDistribution(), 0.5e-3, kLogUniform);
  EXPECT_NEAR(sauterMeanByClassMeans(t).diameter_m * 1e3, by_hand, 1e-12);
}

TEST(Truncation, CutInsideAClassKeepsTheLogUniformShareAboveIt) {
  // Cut at 0.7 mm inside [0.5, 1]: ln(1/0.7)/ln(1/0.5) of the class's 1.23 % stays.
  const double kept_of_class = 1.23 * std::log(1.0 / 0.7) / std::log(2.0);
  const double kept = 51.00 + 39.64 + 7.85 + kept_of_class;
  const SizeDistribution t =
      truncateBelow(test::publishedBaseCaseDistribution(), 0.7e-3, kLogUniform);
  ASSERT_EQ(t.classes().size(), 7u);  // [0.5, 1] split into [0.7, 1] and [0.5, 0.7]
  EXPECT_DOUBLE_EQ(t.classes()[3].lower_m, 0.7e-3);
  EXPECT_DOUBLE_EQ(t.classes()[3].upper_m, 1.0e-3);
  EXPECT_NEAR(t.classes()[3].mass_percent, kept_of_class / kept * 100, 1e-12);
  EXPECT_NEAR(t.classes()[0].mass_percent, 51.00 / kept * 100, 1e-12);
  EXPECT_EQ(t.classes()[4].mass_percent, 0.0);
}

TEST(Truncation, CutInsideAClassWithTheNumberLawKeepsItsCubicShareAboveIt) {
  // Cut at 3 mm inside [2, 4.75]: numbers uniform in ln d put mass ~ d^2 dd, so
  // (4.75^3 - 3^3) / (4.75^3 - 2^3) = 0.8084 of the class's 39.64 % stays, against 0.5313 by
  // the mass-log-uniform law; [3, 4.75] then holds 0.3859 of the truncated mass (not 0.2922).
  const double share = (4.75 * 4.75 * 4.75 - 27.0) / (4.75 * 4.75 * 4.75 - 8.0);
  const double kept = 51.00 + 39.64 * share;
  const SizeDistribution t =
      truncateBelow(test::publishedBaseCaseDistribution(), 3e-3, NumberLogUniformLaw{});
  ASSERT_EQ(t.classes().size(), 7u);
  EXPECT_DOUBLE_EQ(t.classes()[1].lower_m, 3e-3);
  EXPECT_DOUBLE_EQ(t.classes()[1].upper_m, 4.75e-3);
  EXPECT_NEAR(t.classes()[1].mass_percent, 39.64 * share / kept * 100, 1e-12);
  EXPECT_NEAR(t.massFractions()[1], 0.3859, 5e-5);
  EXPECT_EQ(t.classes()[2].mass_percent, 0.0);
}

TEST(Truncation, ACutARoundingStepOffAnApertureDoesNotSplitTheClass) {
  const SizeDistribution t =
      truncateBelow(test::publishedBaseCaseDistribution(), 0.5 / 1000.0 * (1 + 1e-15), kLogUniform);
  EXPECT_EQ(t.classes().size(), 6u);
}

TEST(Truncation, CutAtTheBottomSizeChangesNothing) {
  const SizeDistribution full = test::publishedBaseCaseDistribution();
  const SizeDistribution t = truncateBelow(full, full.bottomSize_m(), kLogUniform);
  for (std::size_t i = 0; i < 6; ++i) {
    EXPECT_NEAR(t.classes()[i].mass_percent, full.classes()[i].mass_percent * 100 / 99.98, 1e-12);
  }
}

TEST(Truncation, CutOutsideTheDistributionIsRefused) {
  const SizeDistribution full = test::publishedBaseCaseDistribution();
  EXPECT_THROW(truncateBelow(full, 10e-3, kLogUniform), InputError);
  EXPECT_THROW(truncateBelow(full, 0.1e-3, kLogUniform), InputError);
  EXPECT_THROW(truncateBelow(full, std::nan(""), kLogUniform), InputError);
}

}  // namespace
}  // namespace sinterbed::granulation
