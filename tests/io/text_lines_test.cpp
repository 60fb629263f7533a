// The one text reader of the tools (io/text_lines): comment rules, fields,
// numbers. Dataset and trajectory error messages are tested with their readers.
#include "io/text_lines.hpp"

#include <array>
#include <cmath>
#include <string_view>

#include <gtest/gtest.h>

namespace uno::io {
namespace {

TEST(TextLines, CommentsToEndOfLineDropTrailingComments) {
  const auto lines = data_lines("# header\n1 2 # note\n\n  \r\n3\r\n");
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0].number, 2);
  EXPECT_EQ(lines[0].text, "1 2");
  EXPECT_EQ(lines[1].number, 5);
  EXPECT_EQ(lines[1].text, "3");
}

TEST(TextLines, WholeLineCommentsKeepALaterHash) {
  const auto lines = data_lines("#timestamp [ns],filename\n 200,a#1.png \n,,\n , # c\n", Comments::kWholeLine);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0].number, 2);
  EXPECT_EQ(lines[0].text, "200,a#1.png");
}

TEST(TextLines, SplitFieldsCountsBeyondCapacity) {
  std::array<std::string_view, 2> fields;
  EXPECT_EQ(split_fields("1, 2\t3,,4", fields), 4);
  EXPECT_EQ(fields[0], "1");
  EXPECT_EQ(fields[1], "2");
  EXPECT_EQ(split_fields(" ,\t", fields), 0);
}

TEST(TextLines, NumbersAreWholeTokensWithOneOptionalPlus) {
  double v = 0;
  EXPECT_TRUE(parse_double("+1.5", &v));
  EXPECT_EQ(v, 1.5);
  EXPECT_TRUE(parse_double("-2e3", &v));
  EXPECT_EQ(v, -2000.0);
  EXPECT_TRUE(parse_double("nan", &v));
  EXPECT_TRUE(std::isnan(v));
  for (const char* bad : {"", "+", "+-1", "1.5x", " 1", "1 ", "1,5", "1e400"}) {
    EXPECT_FALSE(parse_double(bad, &v)) << bad;
  }
  EXPECT_FALSE(parse_finite_double("inf", &v));
  EXPECT_FALSE(parse_finite_double("nan", &v));
  EXPECT_TRUE(parse_finite_double("+0.25", &v));
  EXPECT_EQ(v, 0.25);
}

TEST(TextLines, IntegersOutsideIntAreRefusedNotWrapped) {
  int v = 7;
  EXPECT_TRUE(parse_int("+42", &v));
  EXPECT_EQ(v, 42);
  EXPECT_TRUE(parse_int("-2147483648", &v));
  EXPECT_EQ(v, -2147483647 - 1);
  for (const char* bad : {"2147483648", "4294967696", "-2147483649", "3.7", "1e3", "nan"}) {
    EXPECT_FALSE(parse_int(bad, &v)) << bad;
  }
}

TEST(TextLines, LocationNamesFileAndLine) {
  EXPECT_EQ(location("a/times.txt", 3), "a/times.txt:3: ");
  EXPECT_EQ(location("a/times.txt", 0), "a/times.txt: ");
}

}  // namespace
}  // namespace uno::io
