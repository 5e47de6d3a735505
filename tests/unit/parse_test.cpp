// Unit tests for the strict command-line value parsers: the whole text must be consumed,
// numbers must be finite, extents positive. Each rejection is a std::nullopt, never a throw.
#include "apps/common/parse.h"

#include <gtest/gtest.h>

#include <optional>
#include <string>
#include <string_view>

namespace celvk {
namespace {

TEST(ParseFloat, AcceptsDecimalAndExponentForms) {
  EXPECT_EQ(parseFloat("1.5"), 1.5f);
  EXPECT_EQ(parseFloat("-2"), -2.0f);
  EXPECT_EQ(parseFloat("1e3"), 1000.0f);
  EXPECT_EQ(parseFloat("0"), 0.0f);
  EXPECT_EQ(parseFloat("+0.25"), 0.25f);
  EXPECT_EQ(parseFloat("-1.5e-1"), -0.15f);
}

TEST(ParseFloat, RejectsMalformedOrNonFinite) {
  for (const std::string_view text : {"", "abc", "1.5x", "nan", "NaN", "inf", "-inf", "infinity",
                                      "1e39", "1.5 ", "--1", ".", "1,5", "x1.5"})
    EXPECT_EQ(parseFloat(text), std::nullopt) << "'" << text << "'";
}

TEST(ParseFloat, ReadsOnlyTheGivenView) {
  // A view into a longer string: the characters after it must not be parsed.
  const std::string longer = "12345";
  EXPECT_EQ(parseFloat(std::string_view(longer).substr(0, 2)), 12.0f);
}

TEST(ParseUnsigned, AcceptsDecimalIntegers) {
  EXPECT_EQ(parseUnsigned("0"), 0u);
  EXPECT_EQ(parseUnsigned("42"), 42u);
  EXPECT_EQ(parseUnsigned("4294967295"), 4294967295u);  // 2^32 - 1, the largest uint32
}

TEST(ParseUnsigned, RejectsSignsFractionsAndOverflow) {
  for (const std::string_view text :
       {"-1", "4294967296", "99999999999", "1.0", "", "+1", " 1", "1 ", "0x10", "abc", "1e3"})
    EXPECT_EQ(parseUnsigned(text), std::nullopt) << "'" << text << "'";
}

TEST(ParseVec3, AcceptsThreeNumbers) {
  const std::optional<glm::vec3> a = parseVec3("1,2,3");
  ASSERT_TRUE(a.has_value());
  EXPECT_EQ(*a, glm::vec3(1, 2, 3));
  const std::optional<glm::vec3> b = parseVec3("-1.5,0,2e1");
  ASSERT_TRUE(b.has_value());
  EXPECT_EQ(*b, glm::vec3(-1.5f, 0, 20));
}

TEST(ParseVec3, RejectsWrongCountsAndBadComponents) {
  for (const std::string_view text : {"1,2", "1,2,3,4", "1,,3", "a,b,c", "1,2,nan", "", ",,", "1",
                                      "1,2,", ",1,2", "1,2,3,", "1,inf,3", "1;2;3"})
    EXPECT_EQ(parseVec3(text), std::nullopt) << "'" << text << "'";
}

TEST(ParseExtent, AcceptsPositiveWidthByHeight) {
  const std::optional<VkExtent2D> square = parseExtent("256x256");
  ASSERT_TRUE(square.has_value());
  EXPECT_EQ(square->width, 256u);
  EXPECT_EQ(square->height, 256u);
  const std::optional<VkExtent2D> one = parseExtent("1x1");
  ASSERT_TRUE(one.has_value());
  EXPECT_EQ(one->width, 1u);
  EXPECT_EQ(one->height, 1u);
  // Width first: a non-square extent must not come back transposed.
  const std::optional<VkExtent2D> wide = parseExtent("640x480");
  ASSERT_TRUE(wide.has_value());
  EXPECT_EQ(wide->width, 640u);
  EXPECT_EQ(wide->height, 480u);
}

TEST(ParseExtent, RejectsZeroMissingOrMalformedSides) {
  for (const std::string_view text : {"0x10", "10x0", "10", "x10", "10x", "-1x5", "10X10", "", "x",
                                      "10x10x10", "1.5x2", "10 x10", "10x-1"})
    EXPECT_FALSE(parseExtent(text).has_value()) << "'" << text << "'";
}

}  // namespace
}  // namespace celvk
