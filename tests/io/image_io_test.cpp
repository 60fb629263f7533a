// Image decoding: every PNG layout reduced to 8-bit grey with the documented
// integer formulas, JPEG within codec tolerance, and every kind of bad file
// reported as kInput naming the file.
#include "uno/tools/image_io.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <png.h>

#include "fixture_writers.hpp"
#include "support/test_data.hpp"

namespace uno {
namespace {

using test::PngFixture;
using test::ScratchDir;

// Reference formula, written out independently of the library's helper.
std::uint8_t bt601(int r, int g, int b) { return static_cast<std::uint8_t>((77 * r + 150 * g + 29 * b + 128) >> 8); }

// A deterministic pattern with structure in both axes and the full range.
std::uint8_t pattern(int x, int y, int channel) {
  return static_cast<std::uint8_t>((x * 7 + y * 13 + channel * 91 + (x * y) % 31) & 0xFF);
}

Image pattern_image(int width, int height) {
  Image image(width, height);
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) image.at(x, y) = pattern(x, y, 0);
  }
  return image;
}

PngFixture png_fixture(int width, int height, int color_type, int bit_depth = 8) {
  PngFixture f;
  f.width = width;
  f.height = height;
  f.color_type = color_type;
  f.bit_depth = bit_depth;
  return f;
}

PngFixture rgb_fixture(int width, int height, int channels, bool interlaced) {
  PngFixture f = png_fixture(width, height, channels == 4 ? PNG_COLOR_TYPE_RGB_ALPHA : PNG_COLOR_TYPE_RGB);
  f.interlaced = interlaced;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      for (int c = 0; c < channels; ++c) f.rows.push_back(pattern(x, y, c));
    }
  }
  return f;
}

// Decodes path into *image, which must come out width x height.
void decode_sized(const std::filesystem::path& path, int width, int height, Image* image) {
  ASSERT_TRUE(read_gray_image(path.string(), image).ok()) << path;
  ASSERT_EQ(image->width(), width);
  ASSERT_EQ(image->height(), height);
}

void expect_error(const Status& status, const std::filesystem::path& path, const std::string& what) {
  ASSERT_FALSE(status.ok()) << "expected an error for " << path;
  EXPECT_EQ(status.error().code, ErrorCode::kInput);
  EXPECT_NE(status.error().message.find(path.string()), std::string::npos) << status.error().message;
  EXPECT_NE(status.error().message.find(what), std::string::npos)
      << "message '" << status.error().message << "' does not say '" << what << "'";
}

TEST(GrayPng, RoundTripIsExact) {
  ScratchDir dir("io");
  const Image original = pattern_image(37, 23);
  ASSERT_TRUE(write_gray_png((dir / "g.png").string(), original.view()).ok());
  Image decoded;
  ASSERT_NO_FATAL_FAILURE(decode_sized(dir / "g.png", 37, 23, &decoded));
  EXPECT_TRUE(std::equal(original.data(), original.data() + 37 * 23, decoded.data()));
}

TEST(GrayPng, WritesStridedViewsRowByRow) {
  ScratchDir dir("io");
  const Image wide = pattern_image(20, 6);
  const ImageView left_half{wide.data(), 10, 6, 20};
  ASSERT_TRUE(write_gray_png((dir / "half.png").string(), left_half).ok());
  Image decoded;
  ASSERT_TRUE(read_gray_image((dir / "half.png").string(), &decoded).ok());
  ASSERT_EQ(decoded.width(), 10);
  for (int y = 0; y < 6; ++y) {
    for (int x = 0; x < 10; ++x) ASSERT_EQ(decoded.at(x, y), wide.at(x, y)) << x << "," << y;
  }
}

TEST(GrayPng, SameSizedFramesReuseTheStorage) {
  ScratchDir dir("io");
  ASSERT_TRUE(write_gray_png((dir / "a.png").string(), pattern_image(64, 48).view()).ok());
  ASSERT_TRUE(test::write_png_fixture(dir / "c.png", rgb_fixture(64, 48, 3, false)));
  Image frame;
  ASSERT_TRUE(read_gray_image((dir / "c.png").string(), &frame).ok());  // grows once, scratch included
  const std::uint8_t* storage = frame.data();
  for (const char* name : {"a.png", "c.png", "a.png"}) {
    ASSERT_TRUE(read_gray_image((dir / name).string(), &frame).ok());
    EXPECT_EQ(frame.data(), storage) << name << " reallocated";
  }
}

TEST(ColourPng, RgbUsesIntegerBt601) {
  ScratchDir dir("io");
  PngFixture f = png_fixture(6, 1, PNG_COLOR_TYPE_RGB);
  f.rows = {255, 0, 0, 0, 255, 0, 0, 0, 255, 255, 255, 255, 10, 20, 30, 0, 0, 0};
  ASSERT_TRUE(test::write_png_fixture(dir / "rgb.png", f));
  Image gray;
  ASSERT_TRUE(read_gray_image((dir / "rgb.png").string(), &gray).ok());
  // (77*255+128)>>8 = 77, (150*255+128)>>8 = 149, (29*255+128)>>8 = 29,
  // white stays 255, (770+3000+870+128)>>8 = 18.
  const std::vector<int> expected = {77, 149, 29, 255, 18, 0};
  for (int x = 0; x < 6; ++x) EXPECT_EQ(gray.at(x, 0), expected[static_cast<std::size_t>(x)]) << "pixel " << x;
}

TEST(ColourPng, RgbaDropsAlphaAndMatchesFormulaEverywhere) {
  ScratchDir dir("io");
  ASSERT_TRUE(test::write_png_fixture(dir / "rgba.png", rgb_fixture(33, 17, 4, false)));
  Image gray;
  ASSERT_NO_FATAL_FAILURE(decode_sized(dir / "rgba.png", 33, 17, &gray));
  for (int y = 0; y < 17; ++y) {
    for (int x = 0; x < 33; ++x) {
      ASSERT_EQ(gray.at(x, y), bt601(pattern(x, y, 0), pattern(x, y, 1), pattern(x, y, 2))) << x << "," << y;
    }
  }
}

TEST(ColourPng, InterlacedDecodesLikeProgressive) {
  ScratchDir dir("io");
  ASSERT_TRUE(test::write_png_fixture(dir / "p.png", rgb_fixture(29, 19, 3, false)));
  ASSERT_TRUE(test::write_png_fixture(dir / "i.png", rgb_fixture(29, 19, 3, true)));
  Image progressive, interlaced;
  ASSERT_TRUE(read_gray_image((dir / "p.png").string(), &progressive).ok());
  ASSERT_NO_FATAL_FAILURE(decode_sized(dir / "i.png", 29, 19, &interlaced));
  EXPECT_TRUE(std::equal(progressive.data(), progressive.data() + 29 * 19, interlaced.data()));
}

TEST(GrayPng, InterlacedGreyIsExact) {
  ScratchDir dir("io");
  PngFixture f = png_fixture(21, 14, PNG_COLOR_TYPE_GRAY);
  f.interlaced = true;
  for (int y = 0; y < 14; ++y) {
    for (int x = 0; x < 21; ++x) f.rows.push_back(pattern(x, y, 0));
  }
  ASSERT_TRUE(test::write_png_fixture(dir / "gi.png", f));
  Image gray;
  ASSERT_TRUE(read_gray_image((dir / "gi.png").string(), &gray).ok());
  EXPECT_TRUE(std::equal(f.rows.begin(), f.rows.end(), gray.data()));
}

TEST(GrayPng, SixteenBitIsShiftedBy8AndGreyAlphaKeepsGrey) {
  ScratchDir dir("io");
  PngFixture g16 = png_fixture(4, 1, PNG_COLOR_TYPE_GRAY, 16);
  g16.rows = {0x00, 0xFF, 0x01, 0x00, 0xAB, 0xCD, 0xFF, 0xFF};  // 255, 256, 0xABCD, 65535
  ASSERT_TRUE(test::write_png_fixture(dir / "g16.png", g16));
  PngFixture ga = png_fixture(3, 1, PNG_COLOR_TYPE_GRAY_ALPHA);
  ga.rows = {10, 0, 128, 255, 250, 7};
  ASSERT_TRUE(test::write_png_fixture(dir / "ga.png", ga));
  Image gray;
  ASSERT_TRUE(read_gray_image((dir / "g16.png").string(), &gray).ok());
  EXPECT_EQ(gray.at(0, 0), 0);
  EXPECT_EQ(gray.at(1, 0), 1);
  EXPECT_EQ(gray.at(2, 0), 0xAB);
  EXPECT_EQ(gray.at(3, 0), 255);
  ASSERT_TRUE(read_gray_image((dir / "ga.png").string(), &gray).ok());
  EXPECT_EQ(gray.at(0, 0), 10);
  EXPECT_EQ(gray.at(1, 0), 128);
  EXPECT_EQ(gray.at(2, 0), 250);
}

TEST(ColourPng, SixteenBitRgbUsesTheHighBytes) {
  ScratchDir dir("io");
  PngFixture f = png_fixture(1, 1, PNG_COLOR_TYPE_RGB, 16);
  f.rows = {200, 99, 100, 255, 50, 1};  // R=200.., G=100.., B=50..
  ASSERT_TRUE(test::write_png_fixture(dir / "rgb16.png", f));
  Image gray;
  ASSERT_TRUE(read_gray_image((dir / "rgb16.png").string(), &gray).ok());
  EXPECT_EQ(gray.at(0, 0), bt601(200, 100, 50));
}

TEST(ColourPng, PaletteAndOneBitGreyExpand) {
  ScratchDir dir("io");
  PngFixture pal = png_fixture(3, 1, PNG_COLOR_TYPE_PALETTE);
  pal.palette = {255, 0, 0, 0, 0, 255, 40, 80, 120};
  pal.rows = {2, 0, 1};
  ASSERT_TRUE(test::write_png_fixture(dir / "pal.png", pal));
  PngFixture bits = png_fixture(10, 1, PNG_COLOR_TYPE_GRAY, 1);
  bits.rows = {0b10110000, 0b01000000};  // 1 0 1 1 0 0 0 0 | 0 1
  ASSERT_TRUE(test::write_png_fixture(dir / "bits.png", bits));
  Image gray;
  ASSERT_TRUE(read_gray_image((dir / "pal.png").string(), &gray).ok());
  EXPECT_EQ(gray.at(0, 0), bt601(40, 80, 120));
  EXPECT_EQ(gray.at(1, 0), bt601(255, 0, 0));
  EXPECT_EQ(gray.at(2, 0), bt601(0, 0, 255));
  ASSERT_TRUE(read_gray_image((dir / "bits.png").string(), &gray).ok());
  const std::vector<int> expected = {255, 0, 255, 255, 0, 0, 0, 0, 0, 255};
  for (int x = 0; x < 10; ++x) EXPECT_EQ(gray.at(x, 0), expected[static_cast<std::size_t>(x)]) << x;
}

TEST(DepthPng, SixteenBitValuesAreExact) {
  ScratchDir dir("io");
  PngFixture f = png_fixture(3, 2, PNG_COLOR_TYPE_GRAY, 16);
  const std::vector<std::uint16_t> values = {0, 1, 256, 12345, 65535, 40000};
  for (std::uint16_t v : values) {
    f.rows.push_back(static_cast<std::uint8_t>(v >> 8));
    f.rows.push_back(static_cast<std::uint8_t>(v & 0xFF));
  }
  ASSERT_TRUE(test::write_png_fixture(dir / "depth.png", f));
  std::vector<std::uint16_t> decoded;
  int width = 0, height = 0;
  ASSERT_TRUE(read_u16_png((dir / "depth.png").string(), &decoded, &width, &height).ok());
  EXPECT_EQ(width, 3);
  EXPECT_EQ(height, 2);
  EXPECT_EQ(decoded, values);
}

TEST(DepthPng, EightBitOrJpegIsAnErrorNamingTheFile) {
  ScratchDir dir("io");
  ASSERT_TRUE(write_gray_png((dir / "g8.png").string(), pattern_image(4, 4).view()).ok());
  const Image img = pattern_image(16, 16);
  ASSERT_TRUE(test::write_jpeg_fixture(dir / "d.jpg", 16, 16, 1, {img.data(), img.data() + 256}, 90));
  std::vector<std::uint16_t> values;
  int width = 0, height = 0;
  expect_error(read_u16_png((dir / "g8.png").string(), &values, &width, &height), dir / "g8.png", "8-bit grey");
  expect_error(read_u16_png((dir / "d.jpg").string(), &values, &width, &height), dir / "d.jpg", "JPEG");
}

std::vector<std::uint8_t> smooth_rgb(int width, int height) {
  std::vector<std::uint8_t> rgb;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) {
      rgb.push_back(static_cast<std::uint8_t>(40 + 3 * x));
      rgb.push_back(static_cast<std::uint8_t>(30 + 2 * y + x));
      rgb.push_back(static_cast<std::uint8_t>(200 - 2 * x - y));
    }
  }
  return rgb;
}

// Quality-95 baseline JPEG of smooth content: the decoded grey must stay
// within a few levels of the exact values (quantisation error only).
constexpr int kJpegQuality = 95;
constexpr int kJpegToleranceLevels = 4;

TEST(Jpeg, GreyDecodesWithinCodecTolerance) {
  ScratchDir dir("io");
  constexpr int kW = 48, kH = 32;
  std::vector<std::uint8_t> gray_in;
  for (int y = 0; y < kH; ++y) {
    for (int x = 0; x < kW; ++x) gray_in.push_back(static_cast<std::uint8_t>(20 + 4 * x + 2 * y));
  }
  ASSERT_TRUE(test::write_jpeg_fixture(dir / "g.jpg", kW, kH, 1, gray_in, kJpegQuality));
  Image gray;
  ASSERT_NO_FATAL_FAILURE(decode_sized(dir / "g.jpg", kW, kH, &gray));
  int worst = 0;
  for (int i = 0; i < kW * kH; ++i) worst = std::max(worst, std::abs(gray.data()[i] - gray_in[static_cast<std::size_t>(i)]));
  EXPECT_LE(worst, kJpegToleranceLevels);
}

TEST(Jpeg, ColourDecodesToBt601LumaWithinCodecTolerance) {
  ScratchDir dir("io");
  constexpr int kW = 40, kH = 24;
  const std::vector<std::uint8_t> rgb = smooth_rgb(kW, kH);
  ASSERT_TRUE(test::write_jpeg_fixture(dir / "c.jpg", kW, kH, 3, rgb, kJpegQuality));
  Image gray;
  ASSERT_NO_FATAL_FAILURE(decode_sized(dir / "c.jpg", kW, kH, &gray));
  int worst = 0;
  for (int i = 0; i < kW * kH; ++i) {
    const std::uint8_t luma = bt601(rgb[3 * i], rgb[3 * i + 1], rgb[3 * i + 2]);
    worst = std::max(worst, std::abs(gray.data()[i] - luma));
  }
  EXPECT_LE(worst, kJpegToleranceLevels);
}

TEST(Jpeg, DetectedByContentNotByName) {
  ScratchDir dir("io");
  const std::vector<std::uint8_t> rgb = smooth_rgb(16, 8);
  ASSERT_TRUE(test::write_jpeg_fixture(dir / "really_a_jpeg.png", 16, 8, 3, rgb, kJpegQuality));
  ASSERT_TRUE(write_gray_png((dir / "really_a_png.jpg").string(), pattern_image(5, 3).view()).ok());
  Image gray;
  EXPECT_TRUE(read_gray_image((dir / "really_a_jpeg.png").string(), &gray).ok());
  EXPECT_EQ(gray.width(), 16);
  EXPECT_TRUE(read_gray_image((dir / "really_a_png.jpg").string(), &gray).ok());
  EXPECT_EQ(gray.width(), 5);
}

TEST(ImageSize, ReadsHeadersOfBothFormats) {
  ScratchDir dir("io");
  ASSERT_TRUE(write_gray_png((dir / "a.png").string(), pattern_image(31, 7).view()).ok());
  ASSERT_TRUE(test::write_jpeg_fixture(dir / "b.jpg", 16, 8, 3, smooth_rgb(16, 8), kJpegQuality));
  int width = 0, height = 0;
  ASSERT_TRUE(read_image_size((dir / "a.png").string(), &width, &height).ok());
  EXPECT_EQ(width, 31);
  EXPECT_EQ(height, 7);
  ASSERT_TRUE(read_image_size((dir / "b.jpg").string(), &width, &height).ok());
  EXPECT_EQ(width, 16);
  EXPECT_EQ(height, 8);
}

// ---- bad files ------------------------------------------------------------------

TEST(BadImages, MissingFile) {
  ScratchDir dir("io");
  Image gray;
  int width = 0, height = 0;
  expect_error(read_gray_image((dir / "nope.png").string(), &gray), dir / "nope.png", "no such file");
  expect_error(read_image_size((dir / "nope.png").string(), &width, &height), dir / "nope.png", "no such file");
}

TEST(BadImages, NotAnImageOrEmpty) {
  ScratchDir dir("io");
  test::write_text_file(dir / "text.png", "fx fy cx cy\n");
  test::write_text_file(dir / "empty.png", "");
  Image gray;
  expect_error(read_gray_image((dir / "text.png").string(), &gray), dir / "text.png", "not an image");
  expect_error(read_gray_image((dir / "empty.png").string(), &gray), dir / "empty.png", "empty file");
  expect_error(read_gray_image(dir.path().string(), &gray), dir.path(), "directory");
}

// Cut a valid file at several points: header, inside the data, just before
// the end marker. Each must be "truncated", never a crash or a silent grey.
void expect_truncations_reported(const std::filesystem::path& full, const std::filesystem::path& cut) {
  const std::vector<std::uint8_t> bytes = test::read_bytes(full);
  ASSERT_GT(bytes.size(), 64u);
  for (std::size_t keep : {std::size_t{4}, std::size_t{30}, bytes.size() / 2, bytes.size() - 3}) {
    test::write_bytes(cut, {bytes.begin(), bytes.begin() + static_cast<std::ptrdiff_t>(keep)});
    Image gray(3, 3);
    const Status status = read_gray_image(cut.string(), &gray);
    expect_error(status, cut, "truncated");
    EXPECT_EQ(gray.width(), 0) << "a failed decode must not leave a partial image (kept " << keep << " bytes)";
  }
}

TEST(BadImages, TruncatedPng) {
  ScratchDir dir("io");
  ASSERT_TRUE(test::write_png_fixture(dir / "full.png", rgb_fixture(40, 30, 3, false)));
  expect_truncations_reported(dir / "full.png", dir / "cut.png");
}

TEST(BadImages, TruncatedJpeg) {
  ScratchDir dir("io");
  ASSERT_TRUE(test::write_jpeg_fixture(dir / "full.jpg", 64, 48, 3, smooth_rgb(64, 48), kJpegQuality));
  expect_truncations_reported(dir / "full.jpg", dir / "cut.jpg");
}

TEST(BadImages, CorruptPngDataIsReported) {
  ScratchDir dir("io");
  ASSERT_TRUE(write_gray_png((dir / "ok.png").string(), pattern_image(40, 30).view()).ok());
  std::vector<std::uint8_t> bytes = test::read_bytes(dir / "ok.png");
  bytes[bytes.size() / 2] ^= 0x5A;  // inside IDAT: its CRC no longer matches
  test::write_bytes(dir / "bad.png", bytes);
  Image gray;
  expect_error(read_gray_image((dir / "bad.png").string(), &gray), dir / "bad.png", "corrupt PNG");
}

// Stray bytes between header segments (some cameras write them) change no
// pixel and are accepted; a marker inside the entropy-coded data means lost
// data, which libjpeg would paper over with grey, and is an error.
TEST(BadImages, JpegStrayBytesAcceptedButBrokenScanRejected) {
  ScratchDir dir("io");
  ASSERT_TRUE(test::write_jpeg_fixture(dir / "ok.jpg", 64, 48, 3, smooth_rgb(64, 48), kJpegQuality));
  const std::vector<std::uint8_t> bytes = test::read_bytes(dir / "ok.jpg");
  // SOI (2 bytes), then JFIF APP0: FF E0 and a 16-byte segment.
  ASSERT_EQ(bytes[2], 0xFF);
  ASSERT_EQ(bytes[3], 0xE0);
  const std::size_t after_app0 = 4 + (static_cast<std::size_t>(bytes[4]) << 8 | bytes[5]);
  std::vector<std::uint8_t> stray = bytes;
  stray.insert(stray.begin() + static_cast<std::ptrdiff_t>(after_app0), {0x00, 0x17, 0x00});
  test::write_bytes(dir / "stray.jpg", stray);
  Image reference, decoded;
  ASSERT_TRUE(read_gray_image((dir / "ok.jpg").string(), &reference).ok());
  const Status stray_status = read_gray_image((dir / "stray.jpg").string(), &decoded);
  ASSERT_TRUE(stray_status.ok()) << stray_status.error().message;
  EXPECT_TRUE(std::equal(reference.data(), reference.data() + 64 * 48, decoded.data()));

  std::vector<std::uint8_t> broken = bytes;
  const std::size_t middle = broken.size() - broken.size() / 4;  // inside the scan, well past the headers
  broken[middle] = 0xFF;
  broken[middle + 1] = 0xD9;  // an early EOI
  test::write_bytes(dir / "broken.jpg", broken);
  expect_error(read_gray_image((dir / "broken.jpg").string(), &decoded), dir / "broken.jpg", "JPEG");
  EXPECT_EQ(decoded.width(), 0);
}

TEST(BadImages, WriteToMissingDirectoryFails) {
  ScratchDir dir("io");
  const Status status = write_gray_png((dir / "no" / "such" / "dir.png").string(), pattern_image(4, 4).view());
  ASSERT_FALSE(status.ok());
  EXPECT_NE(status.error().message.find("dir.png"), std::string::npos);
  EXPECT_FALSE(std::filesystem::exists(dir / "no"));
}

}  // namespace
}  // namespace uno
