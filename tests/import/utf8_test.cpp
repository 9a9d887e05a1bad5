// UTF-8 validity (RFC 3629) and the \xNN escape of names from files (src/common/utf8.hpp).
#include <gtest/gtest.h>

#include <string>

#include "common/utf8.hpp"

namespace sinew {
namespace {

TEST(Utf8, WellFormedSequencesAreValidAndUnchanged) {
  for (const std::string s : {"", "Hips", "H\xC3\xBC" "fte", "\xE2\x82\xAC", "\xF0\x9F\xA6\x8A", "\xED\x9F\xBF",
                              "\xF4\x8F\xBF\xBF", "back\\slash \\x41"}) {
    EXPECT_TRUE(utf8::valid(s)) << s;
    EXPECT_EQ(utf8::escape_invalid(s), s);
  }
}

TEST(Utf8, IllFormedBytesAreEscapedOneByOne) {
  EXPECT_EQ(utf8::escape_invalid("H\xFC" "fte"), "H\\xFCfte");                 // Latin-1
  EXPECT_EQ(utf8::escape_invalid("\xC0\xAF"), "\\xC0\\xAF");                   // overlong '/'
  EXPECT_EQ(utf8::escape_invalid("\xE0\x80\xAF"), "\\xE0\\x80\\xAF");          // overlong, 3 bytes
  EXPECT_EQ(utf8::escape_invalid("\xED\xA0\x80"), "\\xED\\xA0\\x80");          // a UTF-16 surrogate
  EXPECT_EQ(utf8::escape_invalid("\xF4\x90\x80\x80"), "\\xF4\\x90\\x80\\x80");  // above U+10FFFF
  EXPECT_EQ(utf8::escape_invalid("\xF5"), "\\xF5");
  EXPECT_EQ(utf8::escape_invalid("a\xE2\x82"), "a\\xE2\\x82");                 // truncated at the end
  EXPECT_EQ(utf8::escape_invalid("\xE2\x82" "b\xE2\x82\xAC"), "\\xE2\\x82" "b\xE2\x82\xAC");  // resynchronises
  EXPECT_EQ(utf8::escape_invalid("\x80"), "\\x80");                            // a lone continuation
  EXPECT_EQ(utf8::escape_invalid(std::string("a\0b", 3)), std::string("a\0b", 3));  // NUL is valid UTF-8
  for (const std::string s : {"\xFF", "\xC0\xAF", "\xED\xA0\x80", "a\xE2\x82"}) {
    EXPECT_FALSE(utf8::valid(s)) << s;
    EXPECT_TRUE(utf8::valid(utf8::escape_invalid(s)));
    EXPECT_EQ(utf8::escape_invalid(utf8::escape_invalid(s)), utf8::escape_invalid(s));
  }
}

}  // namespace
}  // namespace sinew
