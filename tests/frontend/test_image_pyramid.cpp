#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>

#include "core/prng.hpp"
#include "frontend/image_pyramid.hpp"
#include "synthetic_images.hpp"
#include "support/death_test_style.hpp"

namespace uno {
namespace {

// Direct 2-D evaluation of the 5x5 binomial kernel (outer product of
// [1 4 6 4 1]) at pixel (2x, 2y) with replicated borders: the definition
// the separable implementation must reproduce exactly.
std::uint8_t reference_downsample(const ImageView& src, int x, int y) {
  constexpr int kTaps[5] = {1, 4, 6, 4, 1};
  int acc = 0;
  for (int j = -2; j <= 2; ++j) {
    for (int i = -2; i <= 2; ++i) {
      const int sx = std::clamp(2 * x + i, 0, src.width - 1);
      const int sy = std::clamp(2 * y + j, 0, src.height - 1);
      acc += kTaps[i + 2] * kTaps[j + 2] * src.at(sx, sy);
    }
  }
  return static_cast<std::uint8_t>((acc + 128) / 256);
}

Image random_image(int width, int height, std::uint64_t seed) {
  Prng prng(seed);
  Image image(width, height);
  for (int i = 0; i < width * height; ++i) image.data()[i] = static_cast<std::uint8_t>(prng.uniform(256));
  return image;
}

TEST(ImagePyramid, LevelSizesHalveRoundingUp) {
  ImagePyramid pyramid;
  ASSERT_TRUE(pyramid.configure(1241, 376, 4).ok());
  ASSERT_EQ(pyramid.levels(), 4);
  const int expected[4][2] = {{1241, 376}, {621, 188}, {311, 94}, {156, 47}};
  const Image image = random_image(1241, 376, 1);
  pyramid.build(image.view());
  for (int l = 0; l < 4; ++l) {
    EXPECT_EQ(pyramid.level(l).width, expected[l][0]) << "level " << l;
    EXPECT_EQ(pyramid.level(l).height, expected[l][1]) << "level " << l;
    EXPECT_GE(pyramid.level(l).stride_bytes, pyramid.level(l).width);
  }
}

TEST(ImagePyramid, LevelZeroIsACopyOfAStridedImage) {
  // A sub-image view with padded rows: the pyramid must honour the stride
  // and own its copy.
  Image big = random_image(80, 60, 2);
  const ImageView sub{big.data() + 3 * 80 + 5, 64, 48, 80};
  ImagePyramid pyramid;
  ASSERT_TRUE(pyramid.configure(64, 48, 3).ok());
  pyramid.build(sub);
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) ASSERT_EQ(pyramid.level(0).at(x, y), sub.at(x, y));
  big.at(5, 3) = static_cast<std::uint8_t>(big.at(5, 3) ^ 0xff);
  EXPECT_NE(pyramid.level(0).at(0, 0), big.at(5, 3));
}

TEST(ImagePyramid, MatchesTheDirectBinomialKernelExactly) {
  // Odd sizes exercise the replicated right/bottom borders.
  const Image image = random_image(101, 77, 3);
  ImagePyramid pyramid;
  ASSERT_TRUE(pyramid.configure(101, 77, 4).ok());
  pyramid.build(image.view());
  for (int l = 1; l < 4; ++l) {
    const ImageView src = pyramid.level(l - 1);
    const ImageView dst = pyramid.level(l);
    for (int y = 0; y < dst.height; ++y)
      for (int x = 0; x < dst.width; ++x)
        ASSERT_EQ(dst.at(x, y), reference_downsample(src, x, y)) << "level " << l << " at " << x << "," << y;
  }
}

TEST(ImagePyramid, KnownValuesOfAStepEdge) {
  // Columns < 16 are 0, >= 16 are 255: level 1 pixel x = 8 (centre 16)
  // sees taps 14..18 = 0,0,255,255,255 -> 255 * 11 / 16 = 175.3 -> 175;
  // x = 7 (centre 14) sees only column 16, weight 1: 255 / 16 = 15.9 -> 16.
  Image image = test::constant_image(32, 16, 0);
  test::fill_rect(image, 16, 0, 32, 16, 255);
  ImagePyramid pyramid;
  ASSERT_TRUE(pyramid.configure(32, 16, 2).ok());
  pyramid.build(image.view());
  const ImageView l1 = pyramid.level(1);
  for (int y = 0; y < l1.height; ++y) {
    EXPECT_EQ(l1.at(6, y), 0);
    EXPECT_EQ(l1.at(7, y), 16);
    EXPECT_EQ(l1.at(8, y), 175);
    EXPECT_EQ(l1.at(9, y), 255);
  }
}

TEST(ImagePyramid, ConstantImageStaysConstant) {
  const Image image = test::constant_image(64, 64, 137);
  ImagePyramid pyramid;
  ASSERT_TRUE(pyramid.configure(64, 64, 4).ok());
  pyramid.build(image.view());
  for (int l = 0; l < 4; ++l) {
    const ImageView v = pyramid.level(l);
    for (int y = 0; y < v.height; ++y)
      for (int x = 0; x < v.width; ++x) ASSERT_EQ(v.at(x, y), 137);
  }
}

TEST(ImagePyramid, ConfigureRejectsBadSizes) {
  ImagePyramid pyramid;
  EXPECT_FALSE(pyramid.configure(kMaxImageWidth + 1, 480, 4).ok());
  EXPECT_FALSE(pyramid.configure(640, kMaxImageHeight + 1, 4).ok());
  EXPECT_FALSE(pyramid.configure(640, 480, 0).ok());
  EXPECT_FALSE(pyramid.configure(640, 480, kMaxPyramidLevels + 1).ok());
  // 40 px -> 20 -> 10 -> 5: a fourth level would be too small to track on.
  EXPECT_FALSE(pyramid.configure(640, 40, 4).ok());
  EXPECT_TRUE(pyramid.configure(640, 40, 3).ok());
  EXPECT_EQ(pyramid.configure(0, 480, 1).error().code, ErrorCode::kUsage);
}

TEST(ImagePyramidDeathTest, BuildWithTheWrongSizeAborts) {
  test::use_threadsafe_death_tests();
  ImagePyramid pyramid;
  ASSERT_TRUE(pyramid.configure(64, 48, 2).ok());
  const Image wrong = test::constant_image(48, 64, 0);
  EXPECT_DEATH(pyramid.build(wrong.view()), "");
}

}  // namespace
}  // namespace uno
