#include "v4l2/grey_conversion.hpp"

#include <gtest/gtest.h>

#include <vector>

namespace uno::platform {
namespace {

constexpr int kWidth = 6;
constexpr int kHeight = 3;
constexpr std::size_t kPadding = 4;  // drivers pad lines; the conversion must skip it

std::uint8_t luma(int x, int y) { return static_cast<std::uint8_t>(10 * y + x + 1); }

TEST(GreyConversion, YuyvTakesTheEvenBytesOfEachLine) {
  const std::size_t line = 2 * kWidth + kPadding;
  std::vector<std::uint8_t> yuyv(line * kHeight, 0xEE);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      yuyv[y * line + 2 * x] = luma(x, y);
      yuyv[y * line + 2 * x + 1] = static_cast<std::uint8_t>(200 + x);  // U or V: must be ignored
    }
  }
  std::vector<std::uint8_t> grey(kWidth * kHeight);
  grey_from_yuyv(yuyv.data(), line, kWidth, kHeight, grey.data());
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) EXPECT_EQ(grey[y * kWidth + x], luma(x, y)) << x << "," << y;
  }
}

TEST(GreyConversion, Nv12TakesTheYPlaneAndIgnoresUv) {
  const std::size_t line = kWidth + kPadding;
  std::vector<std::uint8_t> nv12(line * kHeight * 3 / 2, 0x80);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) nv12[y * line + x] = luma(x, y);
  }
  std::vector<std::uint8_t> grey(kWidth * kHeight);
  grey_from_nv12(nv12.data(), line, kWidth, kHeight, grey.data());
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) EXPECT_EQ(grey[y * kWidth + x], luma(x, y));
  }
}

TEST(GreyConversion, GreyCopiesRowsWithoutThePadding) {
  const std::size_t line = kWidth + kPadding;
  std::vector<std::uint8_t> src(line * kHeight, 0xEE);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) src[y * line + x] = luma(x, y);
  }
  std::vector<std::uint8_t> grey(kWidth * kHeight, 0);
  grey_from_grey(src.data(), line, kWidth, kHeight, grey.data());
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) EXPECT_EQ(grey[y * kWidth + x], luma(x, y));
  }
  EXPECT_EQ(grey_source_bytes(line, kHeight), line * kHeight);
}

}  // namespace
}  // namespace uno::platform
