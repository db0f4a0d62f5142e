// A run recipe's granules (app/prepare_granules.cpp): a cut inside a sieve class splits the
// class's mass with the law the DEM samples it with (granulation.within_class), so that the
// mass the pack recipe gives the kept part is the mass of the particles the DEM draws there.

#include <gtest/gtest.h>

#include <cmath>

#include "run_recipe.hpp"

namespace {

// The base case cut at 3 mm, inside [2, 4.75] mm (not an aperture).
sinterbed::app::RunRecipe cutAt3mm(const std::string& within_class) {
  sinterbed::app::RunRecipe r;
  r.source = "cut3.toml";
  r.blend = "base_case";
  r.material = "base_case_sinter";
  r.cutSize = 3e-3;
  r.withinClass = within_class;
  return r;
}

double keptShareOf2To475(double share_above_3mm) {
  return 39.64 * share_above_3mm / (51.00 + 39.64 * share_above_3mm);
}

TEST(PrepareGranules, ACutInsideAClassSplitsItByTheNumberLawTheDemSamples) {
  // Numbers uniform in ln d: mass ~ d^2 dd, (4.75^3 - 3^3) / (4.75^3 - 2^3) of the class above 3 mm.
  const double share = (4.75 * 4.75 * 4.75 - 27.0) / (4.75 * 4.75 * 4.75 - 8.0);
  const auto g = sinterbed::app::prepareGranules(cutAt3mm("number-log-uniform"));
  const auto& c = g.distribution.classes();
  ASSERT_EQ(c.size(), 7u);
  EXPECT_DOUBLE_EQ(c[1].lower_m, 3e-3);
  EXPECT_NEAR(g.distribution.massFractions()[1], keptShareOf2To475(share), 1e-12);  // 0.3859
  EXPECT_NEAR(g.distribution.massFractions()[1], 0.3859, 5e-5);
}

TEST(PrepareGranules, ACutInsideAClassSplitsItByTheMassLawWhenTheRecipeSaysSo) {
  // Mass uniform in ln d: ln(4.75/3) / ln(4.75/2) of the class above 3 mm.
  const double share = std::log(4.75 / 3.0) / std::log(4.75 / 2.0);
  const auto g = sinterbed::app::prepareGranules(cutAt3mm("mass-log-uniform"));
  EXPECT_NEAR(g.distribution.massFractions()[1], keptShareOf2To475(share), 1e-12);  // 0.2922
}

TEST(PrepareGranules, AnUnknownWithinClassLawIsRefused) {
  EXPECT_THROW(sinterbed::app::prepareGranules(cutAt3mm("uniform")), sinterbed::app::RunRecipeError);
}

}  // namespace
