#pragma once
// The Sauter mean (surface-volume mean) diameter of a size distribution.

#include <string>
#include <vector>

#include "sinterbed/granulation/class_mean.hpp"
#include "sinterbed/granulation/size_distribution.hpp"
#include "sinterbed/granulation/within_class_law.hpp"

namespace sinterbed::granulation {

struct SauterMean {
  double diameter_m = 0.0;
  ClassMeanConvention convention = kPublishedClassMeanConvention;
  std::vector<double> class_mean_sizes_m;  // d_i used, one per class, coarsest first
  // e.g. "arithmetic class means (lower + upper) / 2, pan [0.125, 0.25] mm"
  std::string describe() const;
};

// The pot-grate study's relation, d = 100 / sum(x_i / d_i), with x_i the class mass % over the
// table's own total: d = sum(x_i) / sum(x_i / d_i), d_i the class mean size by `convention`.
// A table summing to 99.64 % would otherwise give a mean 0.36 % high; the base case sums to
// 99.98 and gives 3.7813 mm (3.7821 mm over 100), both the published 3.78.
SauterMean sauterMeanByClassMeans(const SizeDistribution& distribution,
                                  ClassMeanConvention convention = kPublishedClassMeanConvention);

// The Sauter mean of the continuous distribution the sampler draws from:
// 1 / sum(w_i E_i[1/d]), w_i the renormalised mass fractions, E_i the law's mass-weighted mean.
// Smaller than the class-mean figure: base case 3.4175 mm full, 3.5268 mm truncated at 0.5 mm
// (log-uniform), against 3.7813 and 3.9054 mm by arithmetic class means.
double sauterMeanOfLaw(const SizeDistribution& distribution, const WithinClassSizeLaw& law);

// Of a list of sampled diameters: sum(d^3) / sum(d^2).
double sauterMeanOfSample(const std::vector<double>& diameters_m);

}  // namespace sinterbed::granulation
