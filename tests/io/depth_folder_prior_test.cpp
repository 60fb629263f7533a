// DepthFolderPrior: per-frame depth maps from a folder (16-bit PNG or raw
// float32), the n-th sorted file for frame n, errors named at open.
#include "io/depth_folder_prior.hpp"

#include <png.h>

#include <bit>
#include <cmath>
#include <cstring>
#include <limits>

#include <gtest/gtest.h>

#include "fixture_writers.hpp"
#include "support/allocation_counter.hpp"
#include "support/test_data.hpp"

namespace uno::io {
namespace {

constexpr int kW = 6;
constexpr int kH = 4;

// code(u, v) = 1000 + 10 * v + u, except a no-depth (0) and a saturated
// (65535) pixel; offset tells the frames apart.
std::vector<std::uint16_t> depth_codes(int width, int height, int offset) {
  std::vector<std::uint16_t> codes(static_cast<std::size_t>(width * height));
  for (int v = 0; v < height; ++v) {
    for (int u = 0; u < width; ++u) codes[static_cast<std::size_t>(v * width + u)] = static_cast<std::uint16_t>(1000 + offset + 10 * v + u);
  }
  codes[1] = 0;
  codes[2] = 65535;
  return codes;
}

void write_depth_png(const std::filesystem::path& path, int width, int height, int offset) {
  test::PngFixture f;
  f.width = width;
  f.height = height;
  f.color_type = PNG_COLOR_TYPE_GRAY;
  f.bit_depth = 16;
  for (std::uint16_t code : depth_codes(width, height, offset)) {
    f.rows.push_back(static_cast<std::uint8_t>(code >> 8));
    f.rows.push_back(static_cast<std::uint8_t>(code & 0xFF));
  }
  ASSERT_TRUE(test::write_png_fixture(path, f));
}

void write_depth_f32(const std::filesystem::path& path, const std::vector<float>& values) {
  std::vector<std::uint8_t> bytes;
  for (float value : values) {
    const auto bits = std::bit_cast<std::uint32_t>(value);
    for (int i = 0; i < 4; ++i) bytes.push_back(static_cast<std::uint8_t>(bits >> (8 * i)));
  }
  test::write_bytes(path, bytes);
}

Frame frame(std::uint64_t index) { return Frame{index, 0, ImageView{}}; }

TEST(DepthFolderPrior, PngMapsInFileNameOrderScaledWithNoDepthCodes) {
  test::ScratchDir dir("depth_prior");
  // Written out of order: the n-th name in sorted order is frame n.
  write_depth_png(dir / "000002.png", kW, kH, 200);
  write_depth_png(dir / "000000.png", kW, kH, 0);
  write_depth_png(dir / "000001.png", kW, kH, 100);
  test::write_text_file(dir / "notes.txt", "ignored");
  auto prior = DepthFolderPrior::open(dir.path(), kW, kH, 3, 0.5);
  ASSERT_TRUE(prior.ok()) << prior.error().message;
  EXPECT_EQ((*prior)->map_count(), 3);
  EXPECT_FALSE((*prior)->depth_at(3, 2).has_value()) << "nothing loaded yet";

  ASSERT_TRUE((*prior)->load(frame(1)).ok());
  EXPECT_FLOAT_EQ((*prior)->depth_at(3, 2).value_or(-1), 0.5f * (1100 + 20 + 3));
  // Nearest pixel: (3.4, 1.6) is pixel (3, 2).
  EXPECT_FLOAT_EQ((*prior)->depth_at(3.4f, 1.6f).value_or(-1), 0.5f * (1100 + 20 + 3));
  EXPECT_FALSE((*prior)->depth_at(1, 0).has_value()) << "code 0 is no depth";
  EXPECT_FALSE((*prior)->depth_at(2, 0).has_value()) << "code 65535 is no depth";
  EXPECT_FALSE((*prior)->depth_at(-1, 1).has_value());
  EXPECT_FALSE((*prior)->depth_at(kW - 0.4f, 1).has_value());
  EXPECT_FALSE((*prior)->depth_at(1, kH).has_value());
  EXPECT_FALSE((*prior)->depth_at(std::numeric_limits<float>::quiet_NaN(), 1).has_value());

  ASSERT_TRUE((*prior)->load(frame(2)).ok());
  EXPECT_FLOAT_EQ((*prior)->depth_at(0, 0).value_or(-1), 0.5f * 1200);
  EXPECT_NE((*prior)->describe().find("3 maps, 16-bit PNG x 0.5"), std::string::npos) << (*prior)->describe();
}

TEST(DepthFolderPrior, RawFloatMapsWithInvalidValues) {
  test::ScratchDir dir("depth_prior");
  std::vector<float> values(kW * kH, 2.5f);
  values[0] = 0.0f;
  values[1] = -1.0f;
  values[2] = std::numeric_limits<float>::quiet_NaN();
  values[3] = std::numeric_limits<float>::infinity();
  values[kW + 4] = 7.25f;
  write_depth_f32(dir / "a.f32", values);
  auto prior = DepthFolderPrior::open(dir.path(), kW, kH, 1);
  ASSERT_TRUE(prior.ok()) << prior.error().message;
  ASSERT_TRUE((*prior)->load(frame(0)).ok());
  for (int u = 0; u < 4; ++u) EXPECT_FALSE((*prior)->depth_at(static_cast<float>(u), 0).has_value()) << u;
  EXPECT_FLOAT_EQ((*prior)->depth_at(4, 1).value_or(-1), 7.25f);
  EXPECT_FLOAT_EQ((*prior)->depth_at(5, 3).value_or(-1), 2.5f);
}

TEST(DepthFolderPrior, OpenErrorsNameTheFolderOrFile) {
  test::ScratchDir dir("depth_prior");
  auto missing = DepthFolderPrior::open(dir / "nope", kW, kH, 1);
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::kInput);
  EXPECT_NE(missing.error().message.find("missing folder"), std::string::npos) << missing.error().message;

  test::write_text_file(dir / "readme.txt", "no maps");
  auto empty = DepthFolderPrior::open(dir.path(), kW, kH, 1);
  ASSERT_FALSE(empty.ok());
  EXPECT_NE(empty.error().message.find("no depth maps"), std::string::npos) << empty.error().message;

  write_depth_png(dir / "0.png", kW, kH, 0);
  write_depth_png(dir / "1.png", kW, kH, 0);
  auto few = DepthFolderPrior::open(dir.path(), kW, kH, 3);
  ASSERT_FALSE(few.ok());
  EXPECT_NE(few.error().message.find("has 2 depth map(s), the source has 3 frames"), std::string::npos)
      << few.error().message;

  auto wrong_size = DepthFolderPrior::open(dir.path(), kW + 1, kH, 2);
  ASSERT_FALSE(wrong_size.ok());
  EXPECT_EQ(wrong_size.error().code, ErrorCode::kInput);
  EXPECT_NE(wrong_size.error().message.find("0.png: depth map is 6x4, the images are 7x4"), std::string::npos)
      << wrong_size.error().message;

  EXPECT_EQ(DepthFolderPrior::open(dir.path(), kW, kH, 2, 0.0).error().code, ErrorCode::kUsage);
}

TEST(DepthFolderPrior, RawSizeIsCheckedAtOpen) {
  test::ScratchDir dir("depth_prior");
  write_depth_f32(dir / "0.raw", std::vector<float>(kW * kH - 1, 1.0f));
  auto prior = DepthFolderPrior::open(dir.path(), kW, kH, 1);
  ASSERT_FALSE(prior.ok());
  EXPECT_NE(prior.error().message.find("0.raw: 92 bytes"), std::string::npos) << prior.error().message;
}

TEST(DepthFolderPrior, LoadErrorsNameTheFile) {
  test::ScratchDir dir("depth_prior");
  write_depth_png(dir / "0.png", kW, kH, 0);
  write_depth_png(dir / "1.png", kW, kH + 1, 0);  // another size than the first
  test::write_bytes(dir / "2.png", {0x89, 'P', 'N', 'G', 1, 2, 3});  // corrupt
  write_depth_f32(dir / "3.f32", std::vector<float>(kW * kH + 1, 1.0f));  // too long
  auto prior = DepthFolderPrior::open(dir.path(), kW, kH, std::nullopt);
  ASSERT_TRUE(prior.ok()) << prior.error().message;
  ASSERT_TRUE((*prior)->load(frame(0)).ok());

  const Status resized = (*prior)->load(frame(1));
  ASSERT_FALSE(resized.ok());
  EXPECT_NE(resized.error().message.find("1.png: depth map is 6x5"), std::string::npos) << resized.error().message;
  EXPECT_FALSE((*prior)->depth_at(3, 2).has_value()) << "a failed load leaves no stale map";

  const Status corrupt = (*prior)->load(frame(2));
  ASSERT_FALSE(corrupt.ok());
  EXPECT_EQ(corrupt.error().code, ErrorCode::kInput);
  EXPECT_NE(corrupt.error().message.find("2.png"), std::string::npos) << corrupt.error().message;

  const Status long_raw = (*prior)->load(frame(3));
  ASSERT_FALSE(long_raw.ok());
  EXPECT_NE(long_raw.error().message.find("3.f32: not a 6x4 float32 depth map"), std::string::npos)
      << long_raw.error().message;

  const Status beyond = (*prior)->load(frame(4));
  ASSERT_FALSE(beyond.ok());
  EXPECT_NE(beyond.error().message.find("no depth map for frame 4"), std::string::npos) << beyond.error().message;

  std::filesystem::remove(dir / "0.png");
  const Status removed = (*prior)->load(frame(0));
  ASSERT_FALSE(removed.ok());
  EXPECT_NE(removed.error().message.find("0.png: no such file"), std::string::npos) << removed.error().message;
}

TEST(DepthFolderPrior, LoadAllocatesNothingAfterOpen) {
  test::ScratchDir dir("depth_prior");
  constexpr int kMaps = 20;
  for (int i = 0; i < kMaps; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "%03d.%s", i, i % 2 == 0 ? "png" : "f32");
    if (i % 2 == 0) {
      write_depth_png(dir / name, 64, 48, i);
    } else {
      write_depth_f32(dir / name, std::vector<float>(64 * 48, static_cast<float>(i)));
    }
  }
  auto prior = DepthFolderPrior::open(dir.path(), 64, 48, kMaps);
  ASSERT_TRUE(prior.ok()) << prior.error().message;
  const std::size_t before = test::allocation_count();
  float sum = 0;
  for (int i = 0; i < kMaps; ++i) {
    if (!(*prior)->load(frame(static_cast<std::uint64_t>(i))).ok()) break;
    sum += (*prior)->depth_at(10, 10).value_or(0);
  }
  EXPECT_EQ(test::allocation_count() - before, 0u) << "sum " << sum;
  EXPECT_GT(sum, 0.0f);
}

}  // namespace
}  // namespace uno::io
