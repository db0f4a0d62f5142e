#include "sinterbed/granulation/size_law_selection.hpp"

#include <fmt/format.h>

#include "sinterbed/granulation/input_error.hpp"
#include "sinterbed/config/message_text.hpp"
#include "sinterbed/granulation/log_uniform_law.hpp"
#include "sinterbed/granulation/number_log_uniform_law.hpp"
#include "sinterbed/granulation/rosin_rammler_law.hpp"

namespace sinterbed::granulation {

using config::messageText;

std::unique_ptr<WithinClassSizeLaw> makeWithinClassLaw(std::string_view name,
                                                       const SizeDistribution& distribution) {
  if (name == "log-uniform") return std::make_unique<LogUniformLaw>();
  if (name == "number-log-uniform") return std::make_unique<NumberLogUniformLaw>();
  if (name == "rosin-rammler") {
    return std::make_unique<RosinRammlerLaw>(fitRosinRammler(distribution));
  }
  throw InputError(
      fmt::format("within-class size law '{}': allowed log-uniform (default), number-log-uniform, "
                  "rosin-rammler",
                  messageText(name)));
}

}  // namespace sinterbed::granulation
