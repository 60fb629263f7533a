// Issue 28: a 16-bit PNG holding 12-bit data kept only its top byte, 16
// grey levels. read_sample_bits measures what the samples hold (sBIT, else
// the largest sample) and read_gray_image scales by it; a dataset takes
// the first frame's measure for every frame, so brightness never jumps.
#include <cstdint>
#include <vector>

#include <gtest/gtest.h>
#include <png.h>

#include "fixture_writers.hpp"
#include "support/test_data.hpp"
#include "uno/image.hpp"
#include "uno/tools/dataset.hpp"
#include "uno/tools/image_io.hpp"

namespace uno {
namespace {

using test::PngFixture;
using test::ScratchDir;

// A one-row 16-bit grey PNG of `values` (big-endian, as PNG stores them).
PngFixture grey16(const std::vector<int>& values, int significant_bits = 0) {
  PngFixture f;
  f.width = static_cast<int>(values.size());
  f.height = 1;
  f.color_type = PNG_COLOR_TYPE_GRAY;
  f.bit_depth = 16;
  f.significant_bits = significant_bits;
  for (int v : values) {
    f.rows.push_back(static_cast<std::uint8_t>(v >> 8));
    f.rows.push_back(static_cast<std::uint8_t>(v & 0xFF));
  }
  return f;
}

int sample_bits_of(const ScratchDir& dir, const char* name, const PngFixture& f) {
  EXPECT_TRUE(test::write_png_fixture(dir / name, f));
  const Result<int> bits = read_sample_bits((dir / name).string());
  EXPECT_TRUE(bits.ok()) << bits.error().message;
  return bits.ok() ? *bits : -1;
}

TEST(SixteenBitPng, SampleBitsComeFromTheLargestSampleOrSbit) {
  ScratchDir dir("io16");
  EXPECT_EQ(sample_bits_of(dir, "full.png", grey16({0, 65535})), 16);
  EXPECT_EQ(sample_bits_of(dir, "12.png", grey16({0, 16, 2048, 4095})), 12);
  EXPECT_EQ(sample_bits_of(dir, "12dim.png", grey16({0, 3000})), 12);  // 3000 < 4096: still 12-bit
  EXPECT_EQ(sample_bits_of(dir, "10.png", grey16({5, 1000})), 10);
  EXPECT_EQ(sample_bits_of(dir, "11.png", grey16({1500})), 12);  // odd widths round up
  EXPECT_EQ(sample_bits_of(dir, "dark.png", grey16({3, 200})), 8);
  EXPECT_EQ(sample_bits_of(dir, "sbit.png", grey16({3, 200}, 12)), 12);  // declared beats measured
  PngFixture rgba = grey16({});
  rgba.width = 1;
  rgba.color_type = PNG_COLOR_TYPE_RGB_ALPHA;
  rgba.rows = {0x0F, 0xFF, 0x08, 0x00, 0x00, 0x10, 0xFF, 0xFF};  // R 4095, G 2048, B 16, opaque
  EXPECT_EQ(sample_bits_of(dir, "rgba.png", rgba), 12);          // alpha is not light
  PngFixture g8;
  g8.width = 2;
  g8.height = 1;
  g8.color_type = PNG_COLOR_TYPE_GRAY;
  g8.rows = {1, 2};
  EXPECT_EQ(sample_bits_of(dir, "g8.png", g8), 16);  // nothing to scale
}

TEST(SixteenBitPng, TwelveBitDataUsesAllGreyLevels) {
  ScratchDir dir("io16");
  ASSERT_TRUE(test::write_png_fixture(dir / "12.png", grey16({0, 16, 2048, 4095, 65535})));
  Image gray;
  ASSERT_TRUE(read_gray_image((dir / "12.png").string(), &gray, 12).ok());
  EXPECT_EQ(gray.at(0, 0), 0);
  EXPECT_EQ(gray.at(1, 0), 1);
  EXPECT_EQ(gray.at(2, 0), 128);
  EXPECT_EQ(gray.at(3, 0), 255);
  EXPECT_EQ(gray.at(4, 0), 255);  // beyond 12 bits: saturated, not wrapped
  // Without a measure: the top byte, as before.
  ASSERT_TRUE(read_gray_image((dir / "12.png").string(), &gray).ok());
  EXPECT_EQ(gray.at(2, 0), 8);
  EXPECT_EQ(gray.at(3, 0), 15);
  EXPECT_FALSE(read_gray_image((dir / "12.png").string(), &gray, 17).ok());
}

TEST(SixteenBitPng, ADatasetScalesEveryFrameAsItsFirst) {
  ScratchDir dir("io16");
  std::filesystem::create_directories(dir / "images");
  ASSERT_TRUE(test::write_png_fixture(dir / "images" / "0.png", grey16({0, 2048, 4095, 100})));
  // Brighter than 12 bits later (a glint): saturates rather than rescaling
  // the whole sequence.
  ASSERT_TRUE(test::write_png_fixture(dir / "images" / "1.png", grey16({0, 2048, 8000, 100})));
  test::write_text_file(dir / "times.txt", "0\n0.1\n");
  test::write_text_file(dir / "calib.txt", "100 100 1.5 0\n4 1\n");
  auto dataset = open_dataset(dir.path().string());
  ASSERT_TRUE(dataset.ok()) << dataset.error().message;
  const int expected[2][4] = {{0, 128, 255, 6}, {0, 128, 255, 6}};
  for (const auto& row : expected) {
    auto frame = dataset->source->next();
    ASSERT_TRUE(frame.ok() && frame->has_value());
    for (int x = 0; x < 4; ++x)
      EXPECT_EQ((*frame)->image.at(x, 0), row[x]) << "frame " << (*frame)->index << " x " << x;
  }
}

}  // namespace
}  // namespace uno
