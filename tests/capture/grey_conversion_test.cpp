#include "capture/grey_conversion.hpp"

#include <gtest/gtest.h>

#include <utility>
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
  EXPECT_EQ(grey_source_bytes(line, kWidth, kHeight), line * kHeight);
}

// Found by fuzz_grey_conversion: a driver reporting a bytes-per-line below
// the row's pixels (YUYV at width bytes a line) passed the size check of
// whole lines, and the last row's pixels were read past the buffer. The
// check now covers the last row's pixels, whatever the line length.
TEST(GreyConversion, SourceBytesCoverTheLastRowWhenTheLineIsShort) {
  const std::size_t short_line = kWidth;  // YUYV needs 2 * kWidth
  const std::size_t row_bytes = 2 * kWidth;
  const std::size_t needed = grey_source_bytes(short_line, row_bytes, kHeight);
  EXPECT_EQ(needed, short_line * (kHeight - 1) + row_bytes);
  EXPECT_GT(needed, short_line * kHeight);
  // A buffer of exactly that size converts without reading past its end (ASan checks).
  std::vector<std::uint8_t> yuyv(needed, 0x10);
  std::vector<std::uint8_t> grey(kWidth * kHeight);
  grey_from_yuyv(yuyv.data(), short_line, kWidth, kHeight, grey.data());
  EXPECT_EQ(grey.back(), 0x10);
  EXPECT_EQ(grey_source_bytes(short_line, row_bytes, 0), 0u);
}

TEST(GreyConversion, UyvyTakesTheOddBytesOfEachLine) {
  const std::size_t line = 2 * kWidth + kPadding;
  std::vector<std::uint8_t> uyvy(line * kHeight, 0xEE);
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) {
      uyvy[y * line + 2 * x] = static_cast<std::uint8_t>(200 + x);  // U or V: must be ignored
      uyvy[y * line + 2 * x + 1] = luma(x, y);
    }
  }
  std::vector<std::uint8_t> grey(kWidth * kHeight);
  grey_from_uyvy(uyvy.data(), line, kWidth, kHeight, grey.data());
  for (int y = 0; y < kHeight; ++y) {
    for (int x = 0; x < kWidth; ++x) EXPECT_EQ(grey[y * kWidth + x], luma(x, y)) << x << "," << y;
  }
}

// One line of pixels in R, G, B byte order: white, black, pure red, green, blue, mid grey.
std::vector<std::uint8_t> rgb_line(std::size_t line) {
  const std::uint8_t pixels[kWidth][3] = {{255, 255, 255}, {0, 0, 0}, {255, 0, 0}, {0, 255, 0}, {0, 0, 255}, {128, 128, 128}};
  std::vector<std::uint8_t> bytes(line, 0xEE);
  for (int x = 0; x < kWidth; ++x) {
    for (int c = 0; c < 3; ++c) bytes[3 * x + c] = pixels[x][c];
  }
  return bytes;
}

// (77 R + 150 G + 29 B + 128) >> 8 for the pixels above.
constexpr std::uint8_t kRgbLuma[kWidth] = {255, 0, 77, 149, 29, 128};

TEST(GreyConversion, RgbBytesGiveIntegerBt601Luma) {
  const std::size_t line = 3 * kWidth + kPadding;
  std::vector<std::uint8_t> rgb = rgb_line(line);
  std::vector<std::uint8_t> grey(kWidth);
  grey_from_rgb_bytes(rgb.data(), line, kWidth, 1, grey.data());
  for (int x = 0; x < kWidth; ++x) EXPECT_EQ(grey[x], kRgbLuma[x]) << x;
}

TEST(GreyConversion, BgrBytesSwapRedAndBlue) {
  const std::size_t line = 3 * kWidth + kPadding;
  std::vector<std::uint8_t> bgr = rgb_line(line);
  for (int x = 0; x < kWidth; ++x) std::swap(bgr[3 * x], bgr[3 * x + 2]);
  std::vector<std::uint8_t> grey(kWidth);
  grey_from_bgr_bytes(bgr.data(), line, kWidth, 1, grey.data());
  for (int x = 0; x < kWidth; ++x) EXPECT_EQ(grey[x], kRgbLuma[x]) << x;
}

}  // namespace
}  // namespace uno::platform
