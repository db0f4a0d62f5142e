#pragma once
// A sieve analysis as a laboratory reports it, and the checks that make it a size distribution.

#include <string>
#include <vector>

namespace sinterbed::granulation {

// Mass % retained on each aperture (coarsest first), a pan and the top size (the largest
// particle). Sizes in metres; the blend file holds them in mm and converts once on reading.
struct SieveTable {
  std::string name;
  std::string description;
  double top_size_m = 0.0;
  std::vector<double> apertures_m;            // strictly decreasing, all below top_size_m
  std::vector<double> retained_mass_percent;  // one per aperture
  double pan_mass_percent = 0.0;
  // Sieving does not measure it; every class-mean convention needs it (see README).
  double pan_lower_size_m = 0.0;
};

// The sizes a sieve table may hold, m: from a micrometre (finer than any sieve cloth; a pan
// reaching 1e-300 mm made the d^-3 number density infinite and the sampler's class counts NaN)
// to a metre (a lump that no pot holds).
inline constexpr double kMinSieveSize_m = 1e-6;
inline constexpr double kMaxSieveSize_m = 1.0;

// How far the tabled mass % may sum away from 100 (rounding in published tables: the base case
// sums to 99.98).
inline constexpr double kMassPercentSumTolerance = 0.5;

// Throws InputError naming the first offending field (by its blend-file key, value in mm):
// sizes strictly ordered and within [kMinSieveSize_m, kMaxSieveSize_m], no negatives, a top size
// present, mass % summing to 100 +- 0.5.
void validateSieveTable(const SieveTable& table);

}  // namespace sinterbed::granulation
