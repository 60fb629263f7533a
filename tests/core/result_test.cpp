// Result<T> / Status / UNO_TRY (include/uno/result.hpp).
#include <memory>
#include <string>

#include <gtest/gtest.h>

#include "uno/result.hpp"
#include "support/death_test_style.hpp"

namespace uno {
namespace {

Result<int> parse_positive(int v) {
  if (v <= 0) return usage_error("value must be positive, got " + std::to_string(v));
  return v;
}

// Stops at the first failure and passes its error up unchanged.
Result<int> sum_of_positives(int a, int b, int* evaluated) {
  UNO_TRY(parse_positive(a));
  ++*evaluated;
  UNO_TRY(parse_positive(b));
  ++*evaluated;
  return a + b;
}

Status check_all(int a, int b) {
  int evaluated = 0;
  UNO_TRY(sum_of_positives(a, b, &evaluated));
  return ok_status();
}

TEST(Result, HoldsAValue) {
  const Result<int> r = parse_positive(5);
  ASSERT_TRUE(r.ok());
  EXPECT_TRUE(static_cast<bool>(r));
  EXPECT_EQ(r.value(), 5);
  EXPECT_EQ(*r, 5);
}

TEST(Result, HoldsAnError) {
  const Result<int> r = parse_positive(-3);
  ASSERT_FALSE(r.ok());
  EXPECT_FALSE(static_cast<bool>(r));
  EXPECT_EQ(r.error().code, ErrorCode::kUsage);
  EXPECT_EQ(r.error().message, "value must be positive, got -3");
}

TEST(Result, ErrorHelpersSetTheirCodes) {
  EXPECT_EQ(usage_error("u").code, ErrorCode::kUsage);
  EXPECT_EQ(input_error("i").code, ErrorCode::kInput);
  EXPECT_EQ(runtime_error("r").code, ErrorCode::kRuntime);
  // The CLI's exit codes.
  EXPECT_EQ(static_cast<int>(ErrorCode::kUsage), 2);
  EXPECT_EQ(static_cast<int>(ErrorCode::kInput), 3);
  EXPECT_EQ(static_cast<int>(ErrorCode::kRuntime), 4);
}

TEST(Result, TryPropagatesTheFirstError) {
  int evaluated = 0;
  const Result<int> first_bad = sum_of_positives(-1, -2, &evaluated);
  ASSERT_FALSE(first_bad.ok());
  EXPECT_EQ(first_bad.error().message, "value must be positive, got -1");
  EXPECT_EQ(evaluated, 0);

  evaluated = 0;
  const Result<int> second_bad = sum_of_positives(1, -2, &evaluated);
  ASSERT_FALSE(second_bad.ok());
  EXPECT_EQ(second_bad.error().message, "value must be positive, got -2");
  EXPECT_EQ(evaluated, 1);

  evaluated = 0;
  const Result<int> good = sum_of_positives(1, 2, &evaluated);
  ASSERT_TRUE(good.ok());
  EXPECT_EQ(*good, 3);
  EXPECT_EQ(evaluated, 2);
}

TEST(Result, TryConvertsBetweenResultTypes) {
  EXPECT_TRUE(check_all(1, 2).ok());
  const Status bad = check_all(1, 0);
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::kUsage);
  EXPECT_EQ(bad.error().message, "value must be positive, got 0");
}

TEST(Result, CarriesMoveOnlyValues) {
  Result<std::unique_ptr<int>> r = std::make_unique<int>(42);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(*r.value(), 42);
  std::unique_ptr<int> taken = std::move(r).value();
  EXPECT_EQ(*taken, 42);
}

TEST(Result, ArrowReachesTheValue) {
  Result<std::string> r = std::string("camera");
  EXPECT_EQ(r->size(), 6u);
  r->append("s");
  EXPECT_EQ(*r, "cameras");
}

TEST(Result, OkStatusIsOk) { EXPECT_TRUE(ok_status().ok()); }

TEST(ResultDeathTest, ReadingTheValueOfAnErrorAborts) {
  test::use_threadsafe_death_tests();
  const Result<int> r = parse_positive(0);
  EXPECT_DEATH({ [[maybe_unused]] const int v = r.value(); }, "");
}

}  // namespace
}  // namespace uno
