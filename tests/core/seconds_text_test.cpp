#include <limits>

#include <gtest/gtest.h>

#include "core/seconds_text.hpp"

namespace uno {
namespace {

TEST(SecondsText, ParsesEuRoCStampExactly) {
  // A double near 1.4e9 s resolves only ~240 ns, so a parser that went
  // through one could not return these exact values.
  EXPECT_EQ(parse_seconds_text("1403715273.262142976"), TimeNs{1403715273262142976});
  EXPECT_EQ(parse_seconds_text("1403715273.262143135"), TimeNs{1403715273262143135});
}

TEST(SecondsText, ParsesShortFractionsSignsAndExponents) {
  EXPECT_EQ(parse_seconds_text("0.1"), TimeNs{100000000});
  EXPECT_EQ(parse_seconds_text("12"), TimeNs{12000000000});
  EXPECT_EQ(parse_seconds_text(".5"), TimeNs{500000000});
  EXPECT_EQ(parse_seconds_text("3."), TimeNs{3000000000});
  EXPECT_EQ(parse_seconds_text("-1.25"), TimeNs{-1250000000});
  EXPECT_EQ(parse_seconds_text("+2"), TimeNs{2000000000});
  EXPECT_EQ(parse_seconds_text("1.036986e-01"), TimeNs{103698600});
  EXPECT_EQ(parse_seconds_text("1.5E3"), TimeNs{1500000000000});
  EXPECT_EQ(parse_seconds_text("0000.000000001"), TimeNs{1});
}

TEST(SecondsText, RoundsBelowOneNanosecondHalfAwayFromZero) {
  EXPECT_EQ(parse_seconds_text("0.0000000014"), TimeNs{1});
  EXPECT_EQ(parse_seconds_text("0.0000000015"), TimeNs{2});
  EXPECT_EQ(parse_seconds_text("-0.0000000015"), TimeNs{-2});
  EXPECT_EQ(parse_seconds_text("5e-10"), TimeNs{1});
  EXPECT_EQ(parse_seconds_text("4.9e-10"), TimeNs{0});
  EXPECT_EQ(parse_seconds_text("1e-300"), TimeNs{0});
}

TEST(SecondsText, RejectsMalformedAndOverflowingText) {
  for (const char* bad : {"", "-", ".", "1.2.3", "abc", "1e", "1e+", "12x", " 1", "1 ", "nan", "inf", "0x10"}) {
    EXPECT_FALSE(parse_seconds_text(bad).has_value()) << "'" << bad << "'";
  }
  EXPECT_FALSE(parse_seconds_text("9223372037").has_value());  // > int64 max in ns
  EXPECT_FALSE(parse_seconds_text("1e400").has_value());
  EXPECT_EQ(parse_seconds_text("9223372036.854775807"), std::numeric_limits<TimeNs>::max());
}

TEST(SecondsText, FormatsExactlyAndRoundTrips) {
  char buf[kMaxSecondsTextChars + 1];
  ASSERT_EQ(format_seconds_text(buf, sizeof buf, 1403715273262142976), 20);
  EXPECT_STREQ(buf, "1403715273.262142976");
  format_seconds_text(buf, sizeof buf, -1500000000);
  EXPECT_STREQ(buf, "-1.500000000");
  format_seconds_text(buf, sizeof buf, 7);
  EXPECT_STREQ(buf, "0.000000007");
  EXPECT_EQ(format_seconds_text(buf, sizeof buf, std::numeric_limits<TimeNs>::min()), kMaxSecondsTextChars);
  EXPECT_STREQ(buf, "-9223372036.854775808");
  for (const TimeNs t : {TimeNs{0}, TimeNs{-1}, TimeNs{999999999}, TimeNs{1000000000}, TimeNs{-123456789012345}}) {
    ASSERT_GT(format_seconds_text(buf, sizeof buf, t), 0);
    EXPECT_EQ(parse_seconds_text(buf), t) << buf;
  }
  EXPECT_EQ(format_seconds_text(buf, 5, 1403715273262142976), -1);
}

}  // namespace
}  // namespace uno
