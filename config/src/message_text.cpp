#include "sinterbed/config/message_text.hpp"

#include <fmt/format.h>

namespace sinterbed::config {

std::string messageText(std::string_view text) {
  std::string out;
  std::size_t shown = 0;  // characters (UTF-8 lead bytes and escapes), not bytes
  std::size_t i = 0;
  for (; i < text.size(); ++i) {
    const unsigned char c = static_cast<unsigned char>(text[i]);
    const bool continuation = (c & 0xC0) == 0x80;
    if (!continuation && shown == kMessageValueChars) break;
    if (!continuation) ++shown;
    if (c < 0x20 || c == 0x7F) {
      out += fmt::format("\\u{:04x}", c);
    } else {
      out += static_cast<char>(c);
    }
  }
  if (i < text.size()) {
    std::size_t total = shown;
    for (std::size_t j = i; j < text.size(); ++j) {
      total += (static_cast<unsigned char>(text[j]) & 0xC0) != 0x80;
    }
    out += fmt::format("... ({} characters)", total);
  }
  return out;
}

}  // namespace sinterbed::config
