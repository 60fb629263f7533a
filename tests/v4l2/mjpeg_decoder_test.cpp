// The MJPEG path: a known image is encoded here with libjpeg-turbo, the way
// a webcam sends it (YCbCr, 4:2:2 chroma), then decoded by the adapter's
// decoder and compared with its luma.
#include "v4l2/mjpeg_decoder.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <jpeglib.h>

namespace uno::platform {
namespace {

constexpr int kWidth = 64;
constexpr int kHeight = 48;
constexpr int kQuality = 95;

struct Rgb {
  std::uint8_t r, g, b;
};

// Smooth colour gradients: JPEG at high quality keeps them within a few codes.
Rgb pixel(int x, int y) {
  return {static_cast<std::uint8_t>(4 * x), static_cast<std::uint8_t>(5 * y),
          static_cast<std::uint8_t>(128 + 60 * std::sin(0.1 * (x + y)))};
}

// JFIF's luma (BT.601 full range), what the decoder returns.
double luma(const Rgb& p) { return 0.299 * p.r + 0.587 * p.g + 0.114 * p.b; }

std::vector<std::uint8_t> encode(int width, int height) {
  jpeg_compress_struct cinfo{};
  jpeg_error_mgr errors{};
  cinfo.err = jpeg_std_error(&errors);
  jpeg_create_compress(&cinfo);
  unsigned char* out = nullptr;
  unsigned long out_size = 0;
  jpeg_mem_dest(&cinfo, &out, &out_size);
  cinfo.image_width = static_cast<JDIMENSION>(width);
  cinfo.image_height = static_cast<JDIMENSION>(height);
  cinfo.input_components = 3;
  cinfo.in_color_space = JCS_RGB;
  jpeg_set_defaults(&cinfo);
  jpeg_set_quality(&cinfo, kQuality, TRUE);
  cinfo.comp_info[0].h_samp_factor = 2;  // 4:2:2, as UVC cameras send
  cinfo.comp_info[0].v_samp_factor = 1;
  jpeg_start_compress(&cinfo, TRUE);
  std::vector<Rgb> row(static_cast<std::size_t>(width));
  while (cinfo.next_scanline < cinfo.image_height) {
    for (int x = 0; x < width; ++x) row[x] = pixel(x, static_cast<int>(cinfo.next_scanline));
    JSAMPROW rows[1] = {reinterpret_cast<JSAMPROW>(row.data())};
    jpeg_write_scanlines(&cinfo, rows, 1);
  }
  jpeg_finish_compress(&cinfo);
  jpeg_destroy_compress(&cinfo);
  std::vector<std::uint8_t> bytes(out, out + out_size);
  std::free(out);
  return bytes;
}

TEST(MjpegDecoder, DecodesTheLumaOfAColourJpeg) {
  const auto jpeg = encode(kWidth, kHeight);
  MjpegDecoder decoder;
  std::vector<std::uint8_t> grey(kWidth * kHeight);
  for (int repeat = 0; repeat < 2; ++repeat) {  // the decoder is reused frame after frame
    ASSERT_TRUE(decoder.decode(jpeg.data(), jpeg.size(), kWidth, kHeight, grey.data()).ok());
    double worst = 0;
    for (int y = 0; y < kHeight; ++y) {
      for (int x = 0; x < kWidth; ++x) worst = std::max(worst, std::abs(grey[y * kWidth + x] - luma(pixel(x, y))));
    }
    EXPECT_LE(worst, 4.0);
  }
}

TEST(MjpegDecoder, AFrameOfAnotherSizeIsAnError) {
  const auto jpeg = encode(kWidth, kHeight);
  MjpegDecoder decoder;
  std::vector<std::uint8_t> grey(2 * kWidth * kHeight);
  auto status = decoder.decode(jpeg.data(), jpeg.size(), 2 * kWidth, kHeight, grey.data());
  ASSERT_FALSE(status.ok());
  EXPECT_EQ(status.error().message, "MJPEG frame is 64x48, the negotiated size is 128x48");
  // And the decoder still works after it.
  EXPECT_TRUE(decoder.decode(jpeg.data(), jpeg.size(), kWidth, kHeight, grey.data()).ok());
}

TEST(MjpegDecoder, ACorruptOrTruncatedFrameIsAnErrorNotACrash) {
  auto jpeg = encode(kWidth, kHeight);
  MjpegDecoder decoder;
  std::vector<std::uint8_t> grey(kWidth * kHeight);
  std::vector<std::uint8_t> garbage(100, 0x55);
  auto bad = decoder.decode(garbage.data(), garbage.size(), kWidth, kHeight, grey.data());
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("MJPEG frame: "), std::string::npos);
  auto truncated = decoder.decode(jpeg.data(), jpeg.size() / 2, kWidth, kHeight, grey.data());
  EXPECT_FALSE(truncated.ok());
  EXPECT_TRUE(decoder.decode(jpeg.data(), jpeg.size(), kWidth, kHeight, grey.data()).ok());
}

}  // namespace
}  // namespace uno::platform
