#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "frontend/fixed_point_patch.hpp"
#include "frontend/image_pyramid.hpp"
#include "synthetic_images.hpp"

namespace uno {
namespace {

constexpr int kValueScale = 1 << kPatchValueBits;  // one grey level in Q4

std::vector<std::int16_t> sample(const ImageView& image, int border_px, const Vec2f& top_left, int cols, int rows) {
  std::vector<std::int16_t> out(static_cast<std::size_t>(cols * rows));
  sample_patch(image, border_px, quantize_uv(top_left), cols, rows, out.data());
  return out;
}

TEST(FixedPointPatch, QuantisesToNearestQ7IncludingNegatives) {
  EXPECT_EQ(quantize_uv(Vec2f(1.0f, 2.5f)).u_q7, 128);
  EXPECT_EQ(quantize_uv(Vec2f(1.0f, 2.5f)).v_q7, 320);
  EXPECT_EQ(quantize_uv(Vec2f(-0.3f, 0.0f)).u_q7, -38);  // -38.4
  EXPECT_EQ(quantize_uv(Vec2f(0.0f, 10.0f + 1.0f / 256.0f + 1e-4f)).v_q7, 1281);
  EXPECT_EQ(dequantize_uv({-38, 320}), Vec2f(-38.0f / 128.0f, 2.5f));
}

TEST(FixedPointPatch, FlatRegionSamplesToItselfAtAnyFraction) {
  const Image image = test::constant_image(40, 30, 137);
  for (const float f : {0.0f, 0.1f, 0.37f, 0.5f, 0.93f}) {
    for (const std::int16_t v : sample(image.view(), 0, Vec2f(10.0f + f, 7.0f + 0.61f * f), 16, 15)) {
      ASSERT_EQ(v, 137 * kValueScale) << f;
    }
  }
}

TEST(FixedPointPatch, BilinearOnARampWithinOneQ4Step) {
  // I = x + 3 y is reproduced exactly by bilinear interpolation, so the
  // only error is the fixed-point rounding: at most one Q4 step.
  Image image(60, 40);
  for (int y = 0; y < 40; ++y)
    for (int x = 0; x < 60; ++x) image.at(x, y) = static_cast<std::uint8_t>(x + 3 * y);
  const Vec2f top_left(12.3f, 5.7f);
  const FixedPointUv q = quantize_uv(top_left);
  const auto patch = sample(image.view(), 0, top_left, 17, 15);
  for (int row = 0; row < 15; ++row) {
    for (int col = 0; col < 17; ++col) {
      const double x = q.u_q7 / 128.0 + col;
      const double y = q.v_q7 / 128.0 + row;
      const double expected = (x + 3.0 * y) * kValueScale;
      ASSERT_LE(std::abs(patch[static_cast<std::size_t>(row * 17 + col)] - expected), 1.0) << row << "," << col;
    }
  }
}

TEST(FixedPointPatch, OutsideTheImageReplicatesTheEdge) {
  Image image(20, 20);
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 20; ++x) image.at(x, y) = static_cast<std::uint8_t>(10 * (y % 7) + x);
  // Entirely left of the image, integer position: every column is column 0.
  const auto patch = sample(image.view(), 0, Vec2f(-30.0f, 3.0f), 16, 5);
  for (int row = 0; row < 5; ++row)
    for (int col = 0; col < 16; ++col)
      ASSERT_EQ(patch[static_cast<std::size_t>(row * 16 + col)], image.at(0, 3 + row) * kValueScale);
}

TEST(FixedPointPatch, PyramidBorderGivesTheSameValuesAsClamping) {
  const test::SmoothTexture texture(8);
  const Image image = texture.render(64, 48);
  ImagePyramid pyramid;
  ASSERT_TRUE(pyramid.configure(64, 48, 2).ok());
  pyramid.build(image.view());
  for (const Vec2f& top_left : {Vec2f(-6.3f, -2.8f), Vec2f(55.55f, 40.1f), Vec2f(-20.0f, 30.25f)}) {
    for (int l = 0; l < 2; ++l) {
      // border 0 forces the clamping path on the same pixels.
      EXPECT_EQ(sample(pyramid.level(l), kPyramidBorderPx, top_left, 16, 15),
                sample(pyramid.level(l), 0, top_left, 16, 15))
          << top_left.transpose() << " level " << l;
    }
  }
}

}  // namespace
}  // namespace uno
