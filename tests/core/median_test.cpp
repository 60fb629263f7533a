// upper_median_in_place / median_in_place (src/core/median.hpp): the robust
// statistics of the front-end, the geometric expert and the affine depth fit.
#include <algorithm>
#include <array>
#include <span>
#include <vector>

#include <gtest/gtest.h>

#include "core/median.hpp"

namespace uno {
namespace {

TEST(Median, OddCountGivesTheMiddleValue) {
  std::array<double, 5> v{9.0, -1.0, 4.0, 2.0, 7.0};
  EXPECT_EQ(upper_median_in_place(v), 4.0);
  std::array<double, 5> w{9.0, -1.0, 4.0, 2.0, 7.0};
  EXPECT_EQ(median_in_place(w), 4.0);
}

TEST(Median, EvenCountUpperTakesTheUpperMiddleAndMedianTheMean) {
  std::array<double, 4> v{10.0, 1.0, 3.0, 2.0};
  EXPECT_EQ(upper_median_in_place(v), 3.0);
  std::array<double, 4> w{10.0, 1.0, 3.0, 2.0};
  EXPECT_EQ(median_in_place(w), 2.5);
}

TEST(Median, OneValueIsItsOwnMedian) {
  std::array<double, 1> v{-3.5};
  EXPECT_EQ(upper_median_in_place(v), -3.5);
  EXPECT_EQ(median_in_place(v), -3.5);
}

TEST(Median, RepeatedValuesAndASubspan) {
  std::vector<double> v{5.0, 5.0, 1.0, 5.0, 100.0, 100.0, -7.0};
  // Only the first five count: {5, 5, 1, 5, 100}.
  EXPECT_EQ(upper_median_in_place(std::span<double>(v.data(), 5)), 5.0);
  EXPECT_EQ(v[5], 100.0);  // outside the span: untouched
  EXPECT_EQ(v[6], -7.0);
}

TEST(Median, AgreesWithSortingOnManyOrders) {
  // Sorted first: the expectations read off it, and next_permutation then
  // visits every distinct order (8! / 2 with the repeated 8.5).
  std::vector<double> order{0.3, -2.0, 8.5, 8.5, 1.0, 4.25, -0.5, 6.0};
  std::sort(order.begin(), order.end());
  const std::size_t mid = order.size() / 2;
  const double expected_upper = order[mid];
  const double expected_mean = 0.5 * (order[mid - 1] + order[mid]);
  do {
    std::vector<double> a = order, b = order;
    ASSERT_EQ(upper_median_in_place(a), expected_upper);
    ASSERT_EQ(median_in_place(b), expected_mean);
  } while (std::next_permutation(order.begin(), order.end()));
}

}  // namespace
}  // namespace uno
