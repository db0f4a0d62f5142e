#include "sinterbed/granulation/number_log_uniform_law.hpp"

#include <algorithm>
#include <cmath>

namespace sinterbed::granulation {

std::string NumberLogUniformLaw::describe() const {
  return "number-log-uniform within each class: number density 1 / (d ln(upper/lower)), "
         "mass density ~ d^2";
}

double NumberLogUniformLaw::massMeanOfInversePower(const SizeClass& c, int power) const {
  const double a = c.lower_m;
  const double b = c.upper_m;
  const double mass = (b * b * b - a * a * a) / 3.0;  // integral of d^2 over the class
  if (power == 3) return std::log(b / a) / mass;
  const double q = 3.0 - static_cast<double>(power);
  return (std::pow(b, q) - std::pow(a, q)) / (q * mass);
}

double NumberLogUniformLaw::massFractionAbove(const SizeClass& c, double size_m) const {
  if (size_m <= c.lower_m) return 1.0;
  if (size_m >= c.upper_m) return 0.0;
  const double a3 = c.lower_m * c.lower_m * c.lower_m;
  const double b3 = c.upper_m * c.upper_m * c.upper_m;
  const double s3 = size_m * size_m * size_m;
  return std::clamp((b3 - s3) / (b3 - a3), 0.0, 1.0);
}

double NumberLogUniformLaw::sampleByNumber(const SizeClass& c, RandomStream& random) const {
  return sizeAtNumberQuantile(c, random.uniformOpen01());
}

double NumberLogUniformLaw::sizeAtNumberQuantile(const SizeClass& c, double u) const {
  const double d = c.lower_m * std::pow(c.upper_m / c.lower_m, u);
  return std::clamp(d, c.lower_m, c.upper_m);  // rounding only
}

}  // namespace sinterbed::granulation
