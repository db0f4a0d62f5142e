#include "sinterbed/granulation/class_mean.hpp"

#include <fmt/format.h>

#include <cmath>

#include "sinterbed/granulation/input_error.hpp"
#include "sinterbed/config/message_text.hpp"

namespace sinterbed::granulation {

using config::messageText;

double classMeanSize(const SizeClass& size_class, ClassMeanConvention convention) {
  const double lower = size_class.lower_m;
  const double upper = size_class.upper_m;
  switch (convention) {
    case ClassMeanConvention::Arithmetic:
      return 0.5 * (lower + upper);
    case ClassMeanConvention::Geometric:
      return std::sqrt(lower * upper);
    case ClassMeanConvention::Logarithmic:
      return (upper - lower) / std::log(upper / lower);
  }
  throw InputError("class mean: unknown convention");
}

std::string_view conventionName(ClassMeanConvention convention) {
  switch (convention) {
    case ClassMeanConvention::Arithmetic: return "arithmetic";
    case ClassMeanConvention::Geometric: return "geometric";
    case ClassMeanConvention::Logarithmic: return "logarithmic";
  }
  return "unknown";
}

std::string_view conventionFormula(ClassMeanConvention convention) {
  switch (convention) {
    case ClassMeanConvention::Arithmetic: return "(lower + upper) / 2";
    case ClassMeanConvention::Geometric: return "sqrt(lower * upper)";
    case ClassMeanConvention::Logarithmic: return "(upper - lower) / ln(upper / lower)";
  }
  return "unknown";
}

ClassMeanConvention parseClassMeanConvention(std::string_view name) {
  for (auto c : {ClassMeanConvention::Arithmetic, ClassMeanConvention::Geometric,
                 ClassMeanConvention::Logarithmic}) {
    if (name == conventionName(c)) return c;
  }
  throw InputError(fmt::format("class mean convention '{}': allowed arithmetic, geometric, "
                               "logarithmic",
                               messageText(name)));
}

}  // namespace sinterbed::granulation
