// Constants shared by the translation units of DemSystem (system*.cpp).
#pragma once
#include <cstdint>

namespace sinterbed::dem::detail {
/// No interaction is defined for this material pair (or material and wall).
constexpr std::uint16_t kNoInteraction = 0xFFFF;
} // namespace sinterbed::dem::detail
