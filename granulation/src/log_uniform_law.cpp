#include "sinterbed/granulation/log_uniform_law.hpp"

#include <algorithm>
#include <cmath>

namespace sinterbed::granulation {

std::string LogUniformLaw::describe() const {
  return "log-uniform within each class: mass density 1 / (d ln(upper/lower)), "
         "number density ~ d^-4";
}

double LogUniformLaw::massMeanOfInversePower(const SizeClass& c, int power) const {
  const double p = static_cast<double>(power);
  return (std::pow(c.lower_m, -p) - std::pow(c.upper_m, -p)) /
         (p * std::log(c.upper_m / c.lower_m));
}

double LogUniformLaw::massFractionAbove(const SizeClass& c, double size_m) const {
  if (size_m <= c.lower_m) return 1.0;
  if (size_m >= c.upper_m) return 0.0;
  return std::clamp(std::log(c.upper_m / size_m) / std::log(c.upper_m / c.lower_m), 0.0, 1.0);
}

double LogUniformLaw::sampleByNumber(const SizeClass& c, RandomStream& random) const {
  return sizeAtNumberQuantile(c, random.uniformOpen01());
}

double LogUniformLaw::sizeAtNumberQuantile(const SizeClass& c, double u) const {
  const double inverse_cube_lower = 1.0 / (c.lower_m * c.lower_m * c.lower_m);
  const double inverse_cube_upper = 1.0 / (c.upper_m * c.upper_m * c.upper_m);
  const double d =
      std::cbrt(1.0 / (inverse_cube_lower - u * (inverse_cube_lower - inverse_cube_upper)));
  return std::clamp(d, c.lower_m, c.upper_m);  // rounding only
}

}  // namespace sinterbed::granulation
