#pragma once
// Choosing a within-class law by name, as the CLI and recipes do.

#include <memory>
#include <string_view>

#include "sinterbed/granulation/size_distribution.hpp"
#include "sinterbed/granulation/within_class_law.hpp"

namespace sinterbed::granulation {

inline constexpr std::string_view kDefaultWithinClassLaw = "log-uniform";

// "log-uniform" (default: mass uniform in ln d), "number-log-uniform" (numbers uniform in ln d,
// the DEM's default) or "rosin-rammler" (fitted to `distribution`); throws InputError naming the
// allowed names otherwise.
std::unique_ptr<WithinClassSizeLaw> makeWithinClassLaw(std::string_view name,
                                                       const SizeDistribution& distribution);

}  // namespace sinterbed::granulation
