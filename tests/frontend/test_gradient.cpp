#include <gtest/gtest.h>

#include "frontend/frontend_types.hpp"
#include "frontend/gradient.hpp"
#include "synthetic_images.hpp"

namespace uno {
namespace {

Image ramp(int width, int height, int slope_x, int slope_y, int base) {
  Image image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) image.at(x, y) = static_cast<std::uint8_t>(base + slope_x * x + slope_y * y);
  return image;
}

TEST(Gradient, RampGivesScharrGainTimesSlope) {
  const Image image = ramp(40, 30, 3, 2, 10);  // max 10 + 117 + 58 = 185
  GradientImage gradients;
  ASSERT_TRUE(gradients.configure(40, 30).ok());
  gradients.compute(image.view());
  for (int y = 1; y < 29; ++y) {
    for (int x = 1; x < 39; ++x) {
      ASSERT_EQ(gradients.gx(x, y), kScharrGain * 3) << x << "," << y;
      ASSERT_EQ(gradients.gy(x, y), kScharrGain * 2) << x << "," << y;
    }
  }
  // The one-pixel border has no neighbours on one side: defined as 0.
  for (int x = 0; x < 40; ++x) EXPECT_EQ(gradients.gx(x, 0), 0);
  for (int y = 0; y < 30; ++y) EXPECT_EQ(gradients.gy(39, y), 0);
}

TEST(Gradient, SignsFollowBrightnessIncrease) {
  // Brightness decreasing to the right and increasing downwards.
  Image image(20, 20);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) image.at(x, y) = static_cast<std::uint8_t>(200 - 5 * x + 4 * y);
  GradientImage gradients;
  ASSERT_TRUE(gradients.configure(20, 20).ok());
  gradients.compute(image.view());
  EXPECT_EQ(gradients.gx(10, 10), -5 * kScharrGain);
  EXPECT_EQ(gradients.gy(10, 10), 4 * kScharrGain);
}

TEST(Gradient, StepEdgeResponseFollowsTheScharrWeights) {
  // Vertical step between x = 9 and x = 10 from 0 to 100: at x = 9 and 10
  // the difference I(x+1) - I(x-1) is 100 in all three rows -> 16 * 100.
  Image image = test::constant_image(20, 10, 0);
  test::fill_rect(image, 10, 0, 20, 10, 100);
  // A horizontal kink in the edge one row down tests the 3/10/3 weights:
  test::fill_rect(image, 9, 6, 10, 10, 100);  // rows >= 6 step at x = 9
  GradientImage gradients;
  ASSERT_TRUE(gradients.configure(20, 10).ok());
  gradients.compute(image.view());
  EXPECT_EQ(gradients.gx(9, 3), 1600);
  EXPECT_EQ(gradients.gx(10, 3), 1600);
  EXPECT_EQ(gradients.gx(11, 3), 0);
  EXPECT_EQ(gradients.gy(9, 3), 0);
  // Row 5, x = 8: rows 4 and 5 have no step within x = 7..9, row 6 does
  // (I(9) - I(7) = 100): 3 * 100.
  EXPECT_EQ(gradients.gx(8, 5), 300);
  // gy at (9, 5): row 6 minus row 4 is 100 only in the centre column x = 9.
  EXPECT_EQ(gradients.gy(9, 5), 1000);
}

TEST(Gradient, ConfigureRejectsBadSizes) {
  GradientImage gradients;
  EXPECT_FALSE(gradients.configure(2, 10).ok());
  EXPECT_FALSE(gradients.configure(kMaxImageWidth + 1, 10).ok());
}

}  // namespace
}  // namespace uno
