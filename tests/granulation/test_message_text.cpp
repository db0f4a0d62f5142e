// Values repeated in error messages: control characters shown, long values cut.

#include <gtest/gtest.h>

#include <string>

#include "sinterbed/granulation/input_error.hpp"
#include "sinterbed/granulation/material_file.hpp"
#include "sinterbed/config/message_text.hpp"

namespace sinterbed::granulation {
namespace {

using config::kMessageValueChars;
using config::messageText;

TEST(MessageText, ShortPrintableTextIsUnchanged) {
  EXPECT_EQ(messageText("base_case"), "base_case");
  EXPECT_EQ(messageText(""), "");
  EXPECT_EQ(messageText("\xc3\xa9t\xc3\xa9 \xe2\x9c\x93"), "\xc3\xa9t\xc3\xa9 \xe2\x9c\x93");  // UTF-8 kept
}

TEST(MessageText, ControlCharactersAreShownAsEscapes) {
  // A NUL ended the message early (what() is a C string); ESC [31m turned the terminal red.
  EXPECT_EQ(messageText(std::string("a\0b", 3)), "a\\u0000b");
  EXPECT_EQ(messageText("a\x1b[31mred"), "a\\u001b[31mred");
  EXPECT_EQ(messageText("line\nbreak\ttab\x7f"), "line\\u000abreak\\u0009tab\\u007f");
}

TEST(MessageText, LongTextIsCutAndItsLengthSaid) {
  const std::string shown = messageText(std::string(100 * 1024, 'x'));
  EXPECT_EQ(shown, std::string(kMessageValueChars, 'x') + "... (102400 characters)");
  EXPECT_EQ(messageText(std::string(kMessageValueChars, 'y')), std::string(kMessageValueChars, 'y'));
  // characters, not bytes: 100 two-byte characters are cut after 80 whole ones
  std::string accents;
  for (int i = 0; i < 100; ++i) accents += "\xc3\xa9";
  const std::string cut = messageText(accents);
  EXPECT_EQ(cut.substr(0, 2 * kMessageValueChars), accents.substr(0, 2 * kMessageValueChars));
  EXPECT_EQ(cut.substr(2 * kMessageValueChars), "... (100 characters)");
}

TEST(MessageText, AMaterialFileMessageShowsTheEscapeNotTheByte) {
  try {
    parseMaterialToml("[material]\nname = \"a\\u001b[31mred\"\n", "m.toml");
    FAIL();
  } catch (const InputError& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find("material.name = \"a\\u001b[31mred\""), std::string::npos) << message;
    EXPECT_EQ(message.find('\x1b'), std::string::npos) << message;
  }
}

}  // namespace
}  // namespace sinterbed::granulation
