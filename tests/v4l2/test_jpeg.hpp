// A known colour image, JPEG-encoded with libjpeg-turbo the way a webcam
// sends MJPEG (YCbCr 4:2:2), for the MJPEG tests on the host and in the VM.
#pragma once

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include <jpeglib.h>

namespace uno::test {

constexpr int kJpegQuality = 95;
// Worst luma error of the decoded test image at kJpegQuality (smooth gradients).
constexpr double kJpegMaxLumaError = 4.0;

struct Rgb {
  std::uint8_t r, g, b;
};

// Smooth colour gradients: JPEG at high quality keeps them within a few codes.
inline Rgb test_pixel(int x, int y) {
  return {static_cast<std::uint8_t>(128 + 100 * std::sin(0.05 * x)), static_cast<std::uint8_t>(128 + 100 * std::cos(0.04 * y)),
          static_cast<std::uint8_t>(128 + 60 * std::sin(0.1 * (x + y)))};
}

// JFIF's luma (BT.601 full range), what a grey decode returns.
inline double test_luma(int x, int y) {
  const Rgb p = test_pixel(x, y);
  return 0.299 * p.r + 0.587 * p.g + 0.114 * p.b;
}

inline std::vector<std::uint8_t> encode_test_jpeg(int width, int height) {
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
  jpeg_set_quality(&cinfo, kJpegQuality, TRUE);
  cinfo.comp_info[0].h_samp_factor = 2;  // 4:2:2, as UVC cameras send
  cinfo.comp_info[0].v_samp_factor = 1;
  jpeg_start_compress(&cinfo, TRUE);
  std::vector<Rgb> row(static_cast<std::size_t>(width));
  while (cinfo.next_scanline < cinfo.image_height) {
    for (int x = 0; x < width; ++x) row[x] = test_pixel(x, static_cast<int>(cinfo.next_scanline));
    JSAMPROW rows[1] = {reinterpret_cast<JSAMPROW>(row.data())};
    jpeg_write_scanlines(&cinfo, rows, 1);
  }
  jpeg_finish_compress(&cinfo);
  jpeg_destroy_compress(&cinfo);
  std::vector<std::uint8_t> bytes(out, out + out_size);
  std::free(out);
  return bytes;
}

// Worst |decoded - expected luma| over a width x height grey image.
inline double worst_luma_error(const std::uint8_t* grey, int stride, int width, int height) {
  double worst = 0;
  for (int y = 0; y < height; ++y) {
    for (int x = 0; x < width; ++x) worst = std::max(worst, std::abs(grey[y * stride + x] - test_luma(x, y)));
  }
  return worst;
}

}  // namespace uno::test
