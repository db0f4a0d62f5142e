#pragma once
// The default within-class law: mass spread uniformly over ln(d) inside each class.

#include "sinterbed/granulation/within_class_law.hpp"

namespace sinterbed::granulation {

// Mass density in d: 1 / (d ln(upper/lower)), i.e. the cumulative passing curve interpolated
// linearly in log size between apertures, the usual reading of a sieve table. Its number
// density goes as d^-4. Needs lower > 0 (hence the pan lower size). Default because it needs
// no fit and never moves mass between classes or outside the sieved range.
class LogUniformLaw final : public WithinClassSizeLaw {
 public:
  std::string name() const override { return "log-uniform"; }
  std::string describe() const override;
  // (lower^-p - upper^-p) / (p ln(upper/lower))
  double massMeanOfInversePower(const SizeClass& size_class, int power) const override;
  // ln(upper/size) / ln(upper/lower), clamped to [0, 1]
  double massFractionAbove(const SizeClass& size_class, double size_m) const override;
  // Inverse of the number CDF (lower^-3 - d^-3) / (lower^-3 - upper^-3).
  double sampleByNumber(const SizeClass& size_class, RandomStream& random) const override;
  // The size below which a share u of the class's particles lie (that inverse at u).
  double sizeAtNumberQuantile(const SizeClass& size_class, double u) const;
};

}  // namespace sinterbed::granulation
