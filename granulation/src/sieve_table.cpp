#include "sinterbed/granulation/sieve_table.hpp"

#include <fmt/format.h>

#include <cmath>
#include <string>

#include "sinterbed/granulation/input_error.hpp"
#include "sinterbed/config/message_text.hpp"

namespace sinterbed::granulation {

using config::messageText;
namespace {

// Messages quote sizes in mm under the blend-file keys, because that is what the user wrote;
// 6 significant digits hide the m -> mm rounding (4.75e-3 * 1e3 is not exactly 4.75).
std::string toMm(double metres) { return fmt::format("{:g}", metres * 1e3); }

[[noreturn]] void refuse(const SieveTable& table, const std::string& what) {
  throw InputError(fmt::format("sieve table '{}': {}", messageText(table.name), what));
}

// The bounds within rounding: 0.001 mm read from a file is 1e-6 m only to the last bit.
bool isSieveSize(double metres) {
  return std::isfinite(metres) && metres >= kMinSieveSize_m * (1 - 1e-12) &&
         metres <= kMaxSieveSize_m * (1 + 1e-12);
}

const std::string kSizeRange =
    fmt::format("{} to {} mm", toMm(kMinSieveSize_m), toMm(kMaxSieveSize_m));

}  // namespace

void validateSieveTable(const SieveTable& table) {
  if (!isSieveSize(table.top_size_m)) {
    refuse(table, fmt::format("top_size_mm = {}: allowed a size of {} (the largest particle; a "
                              "sieve table needs a top size to bound its top class)",
                              toMm(table.top_size_m), kSizeRange));
  }
  if (table.apertures_m.empty()) {
    refuse(table, "apertures_mm is empty: allowed one or more aperture sizes, coarsest first");
  }
  if (table.retained_mass_percent.size() != table.apertures_m.size()) {
    refuse(table, fmt::format("retained_mass_percent has {} entries: allowed exactly one per "
                              "aperture ({} apertures)",
                              table.retained_mass_percent.size(), table.apertures_m.size()));
  }
  double previous = table.top_size_m;
  for (std::size_t i = 0; i < table.apertures_m.size(); ++i) {
    const double aperture = table.apertures_m[i];
    if (!isSieveSize(aperture)) {
      refuse(table, fmt::format("apertures_mm[{}] = {}: allowed a size of {}", i, toMm(aperture),
                                kSizeRange));
    }
    if (!(aperture < previous)) {
      refuse(table, i == 0 ? fmt::format("apertures_mm[0] = {}: allowed a size below "
                                         "top_size_mm = {} (sizes strictly decreasing)",
                                         toMm(aperture), toMm(previous))
                           : fmt::format("apertures_mm[{}] = {}: allowed a size below "
                                         "apertures_mm[{}] = {} (sizes strictly decreasing, "
                                         "coarsest first)",
                                         i, toMm(aperture), i - 1, toMm(previous)));
    }
    previous = aperture;
  }
  double sum = 0.0;
  for (std::size_t i = 0; i < table.retained_mass_percent.size(); ++i) {
    const double percent = table.retained_mass_percent[i];
    if (!(std::isfinite(percent) && percent >= 0.0 && percent <= 100.0)) {
      refuse(table, fmt::format("retained_mass_percent[{}] = {}: allowed a mass % in [0, 100]",
                                i, percent));
    }
    sum += percent;
  }
  if (!(std::isfinite(table.pan_mass_percent) && table.pan_mass_percent >= 0.0 &&
        table.pan_mass_percent <= 100.0)) {
    refuse(table, fmt::format("pan_mass_percent = {}: allowed a mass % in [0, 100]",
                              table.pan_mass_percent));
  }
  sum += table.pan_mass_percent;
  const double finest = table.apertures_m.back();
  if (!(isSieveSize(table.pan_lower_size_m) && table.pan_lower_size_m < finest)) {
    refuse(table, fmt::format("pan_lower_size_mm = {}: allowed a size of at least {} mm and below "
                              "the finest aperture {} mm",
                              toMm(table.pan_lower_size_m), toMm(kMinSieveSize_m), toMm(finest)));
  }
  if (std::abs(sum - 100.0) > kMassPercentSumTolerance) {
    refuse(table, fmt::format("retained_mass_percent + pan_mass_percent sum to {:g}: allowed "
                              "100 +- {}",
                              sum, kMassPercentSumTolerance));
  }
}

}  // namespace sinterbed::granulation
