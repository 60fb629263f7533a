#include "dataset/decimal_time.hpp"

#include <limits>

#include <gtest/gtest.h>

namespace uno::dataset {
namespace {

TimeNs seconds_ns(const char* text) {
  const auto t_ns = parse_seconds_ns(text);
  EXPECT_TRUE(t_ns.ok()) << text << ": " << t_ns.error().message;
  return t_ns.ok() ? *t_ns : -1;
}

TEST(DecimalTime, ParsesTheDatasetsSecondsExactly) {
  // EuRoC in seconds needs all 19 digits: a double would be off by ~100 ns.
  EXPECT_EQ(seconds_ns("1403715273.262142976"), 1403715273262142976);
  EXPECT_EQ(seconds_ns("1305031102.175304"), 1305031102175304000);  // TUM
  EXPECT_EQ(seconds_ns("0.1037595"), 103759500);                    // KITTI as converted
  EXPECT_EQ(seconds_ns("1.036986e-01"), 103698600);                 // KITTI's own %e
  EXPECT_EQ(seconds_ns("4.540000E+01"), 45400000000);
  EXPECT_EQ(seconds_ns("0.000000e+00"), 0);
  EXPECT_EQ(seconds_ns("12"), 12000000000);
  EXPECT_EQ(seconds_ns("12."), 12000000000);
  EXPECT_EQ(seconds_ns(".5"), 500000000);
  EXPECT_EQ(seconds_ns("+3.25"), 3250000000);
  EXPECT_EQ(seconds_ns("-0.5"), -500000000);
  EXPECT_EQ(seconds_ns("1e-9"), 1);
  EXPECT_EQ(seconds_ns("0e400"), 0);
}

TEST(DecimalTime, RoundsBelowOneNanosecondHalfAwayFromZero) {
  EXPECT_EQ(seconds_ns("0.0000000004999"), 0);
  EXPECT_EQ(seconds_ns("0.0000000005"), 1);
  EXPECT_EQ(seconds_ns("1.9999999999"), 2000000000);
  EXPECT_EQ(seconds_ns("-1.0000000015"), -1000000002);
  EXPECT_EQ(seconds_ns("1e-400"), 0);
}

TEST(DecimalTime, RejectsMalformedAndOutOfRangeText) {
  for (const char* bad : {"", "-", ".", "e5", "1.2.3", "1e", "1e+", "abc", "nan", "inf", "1,5", " 1", "1 ", "0x10",
                          "1e4000", "9223372037", "-9223372037", "1e19"}) {
    const auto t_ns = parse_seconds_ns(bad);
    ASSERT_FALSE(t_ns.ok()) << "'" << bad << "' parsed as " << *t_ns;
    EXPECT_EQ(t_ns.error().code, ErrorCode::kInput);
    EXPECT_NE(t_ns.error().message.find(std::string("'") + bad + "'"), std::string::npos);
  }
  // The largest representable time still parses.
  EXPECT_EQ(seconds_ns("9223372036.854775807"), std::numeric_limits<TimeNs>::max());
}

TEST(DecimalTime, ParsesIntegerNanoseconds) {
  const auto t_ns = parse_integer_ns("1403715273262142976");
  ASSERT_TRUE(t_ns.ok());
  EXPECT_EQ(*t_ns, 1403715273262142976);
  EXPECT_EQ(*parse_integer_ns("-42"), -42);
  for (const char* bad : {"", "1.5", "12a", "99999999999999999999", "+1", " 1"}) {
    EXPECT_FALSE(parse_integer_ns(bad).ok()) << bad;
  }
}

TEST(DecimalTime, FormatsSecondsExactlyAndRoundTrips) {
  EXPECT_EQ(format_seconds(1403715273262142976), "1403715273.262142976");
  EXPECT_EQ(format_seconds(0), "0.000000000");
  EXPECT_EQ(format_seconds(-12000000500), "-12.000000500");
  EXPECT_EQ(format_seconds(std::numeric_limits<TimeNs>::min()), "-9223372036.854775808");
  for (const TimeNs t_ns : {TimeNs{1}, TimeNs{-1}, TimeNs{33333333}, std::numeric_limits<TimeNs>::max()}) {
    EXPECT_EQ(seconds_ns(format_seconds(t_ns).c_str()), t_ns);
  }
}

}  // namespace
}  // namespace uno::dataset
