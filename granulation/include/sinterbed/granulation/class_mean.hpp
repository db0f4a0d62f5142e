#pragma once
// Which single size stands for a size class in the published Sauter-mean relation.

#include <string>
#include <string_view>

#include "sinterbed/granulation/size_class.hpp"

namespace sinterbed::granulation {

enum class ClassMeanConvention {
  Arithmetic,   // (lower + upper) / 2
  Geometric,    // sqrt(lower * upper)
  Logarithmic,  // (upper - lower) / ln(upper / lower): the mass-mean size under a log-uniform law
};

// The convention that, with the pan lower size half the finest aperture (0.125 mm), reproduces
// the pot-grate study's 3.78 mm for the base case (3.781 mm). Geometric and logarithmic class
// means cannot reproduce it for any pan lower size (README, tests/granulation/test_sauter_mean).
// None of the three is the Sauter mean of the sampled particles: see sauterMeanOfLaw.
inline constexpr ClassMeanConvention kPublishedClassMeanConvention = ClassMeanConvention::Arithmetic;

double classMeanSize(const SizeClass& size_class, ClassMeanConvention convention);

std::string_view conventionName(ClassMeanConvention convention);     // "arithmetic", ...
std::string_view conventionFormula(ClassMeanConvention convention);  // "(lower + upper) / 2", ...
// Accepts the names conventionName returns; throws InputError naming the allowed ones.
ClassMeanConvention parseClassMeanConvention(std::string_view name);

}  // namespace sinterbed::granulation
