#pragma once
// Particle numbers spread uniformly over ln(d) inside each class: the DEM's default sampler
// (a run recipe's within_class = "number-log-uniform").

#include "sinterbed/granulation/within_class_law.hpp"

namespace sinterbed::granulation {

// Number density in d: 1 / (d ln(upper/lower)), so the mass density goes as d^2: the class's
// mass sits in its coarse end, unlike LogUniformLaw (mass uniform in ln d, number ~ d^-4).
// Truncating a class the DEM samples this way must split its mass with this law, or the kept
// share disagrees with what the DEM then packs.
class NumberLogUniformLaw final : public WithinClassSizeLaw {
 public:
  std::string name() const override { return "number-log-uniform"; }
  std::string describe() const override;
  // 3 (upper^(3-p) - lower^(3-p)) / ((3-p) (upper^3 - lower^3)); p = 3: 3 ln(upper/lower) / (upper^3 - lower^3)
  double massMeanOfInversePower(const SizeClass& size_class, int power) const override;
  // (upper^3 - size^3) / (upper^3 - lower^3), clamped to [0, 1]
  double massFractionAbove(const SizeClass& size_class, double size_m) const override;
  // lower (upper/lower)^u, u uniform in (0, 1)
  double sampleByNumber(const SizeClass& size_class, RandomStream& random) const override;
  // The size below which a share u of the class's particles lie: lower (upper/lower)^u.
  double sizeAtNumberQuantile(const SizeClass& size_class, double u) const;
};

}  // namespace sinterbed::granulation
