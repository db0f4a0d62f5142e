#pragma once
// A value from an input file as an error message shows it: one short line a terminal prints as
// it is, whatever the file held.

#include <cstddef>
#include <string>
#include <string_view>

namespace sinterbed::config {

// The longest value a message repeats whole; longer ones are cut, with their length said.
inline constexpr std::size_t kMessageValueChars = 80;

// `text` with control characters (a NUL, which would end the message early, a newline, a
// terminal escape) written as \u0000-style escapes, and cut after kMessageValueChars
// characters: "xxxx... (102400 characters)". UTF-8 is kept as it is.
std::string messageText(std::string_view text);

}  // namespace sinterbed::config
