#include "sinterbed/granulation/sauter_mean.hpp"

#include <fmt/format.h>

namespace sinterbed::granulation {

std::string SauterMean::describe() const {
  return fmt::format("{} class means {}", conventionName(convention), conventionFormula(convention));
}

SauterMean sauterMeanByClassMeans(const SizeDistribution& distribution,
                                  ClassMeanConvention convention) {
  SauterMean result;
  result.convention = convention;
  // Over the table's own total, not 100: a table is accepted summing to 100 +- 0.5 (rounded
  // published percents), and 100 / sum would then scale the mean by 100 / total.
  double sum_x_over_d = 0.0;
  for (const SizeClass& c : distribution.classes()) {
    const double d = classMeanSize(c, convention);
    result.class_mean_sizes_m.push_back(d);
    sum_x_over_d += c.mass_percent / d;
  }
  result.diameter_m = distribution.totalMassPercent() / sum_x_over_d;
  return result;
}

double sauterMeanOfLaw(const SizeDistribution& distribution, const WithinClassSizeLaw& law) {
  const std::vector<double> w = distribution.massFractions();
  double sum = 0.0;
  for (std::size_t i = 0; i < w.size(); ++i) {
    if (w[i] > 0.0) sum += w[i] * law.massMeanOfInversePower(distribution.classes()[i], 1);
  }
  return 1.0 / sum;
}

double sauterMeanOfSample(const std::vector<double>& diameters_m) {
  double cubes = 0.0;
  double squares = 0.0;
  for (double d : diameters_m) {
    squares += d * d;
    cubes += d * d * d;
  }
  return cubes / squares;
}

}  // namespace sinterbed::granulation
