// Base64 against the test vectors of RFC 4648, section 10, and the malformed cases.
#include "Libs/Text/Base64.h"

#include <gtest/gtest.h>

namespace tessera
{
namespace
{
std::vector<std::uint8_t> bytes(std::string_view s)
{
  return {s.begin(), s.end()};
}
} // namespace

TEST(Base64, EncodesTheRfcVectors)
{
  EXPECT_EQ(base64Encode(bytes("")), "");
  EXPECT_EQ(base64Encode(bytes("f")), "Zg==");
  EXPECT_EQ(base64Encode(bytes("fo")), "Zm8=");
  EXPECT_EQ(base64Encode(bytes("foo")), "Zm9v");
  EXPECT_EQ(base64Encode(bytes("foob")), "Zm9vYg==");
  EXPECT_EQ(base64Encode(bytes("fooba")), "Zm9vYmE=");
  EXPECT_EQ(base64Encode(bytes("foobar")), "Zm9vYmFy");
  // The last two characters of the alphabet: 0xfb 0xff -> 111110 111111 1111(00).
  EXPECT_EQ(base64Encode({0xfb, 0xff}), "+/8=");
}

TEST(Base64, DecodesWhatItEncodesAndRejectsTheMalformed)
{
  for(const char* s : {"", "f", "fo", "foo", "foob", "fooba", "foobar"})
    EXPECT_EQ(base64Decode(base64Encode(bytes(s))), bytes(s)) << s;
  EXPECT_EQ(base64Decode("+/8="), (std::vector<std::uint8_t>{0xfb, 0xff}));
  EXPECT_FALSE(base64Decode("Zm9"));  // not a multiple of 4
  EXPECT_FALSE(base64Decode("Zm9*")); // outside the alphabet
  EXPECT_FALSE(base64Decode("Z=9v")); // padding only at the end
  EXPECT_FALSE(base64Decode("Zm=v"));
}
} // namespace tessera
