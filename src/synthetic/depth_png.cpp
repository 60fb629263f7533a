#include "synthetic/depth_png.hpp"

#include <png.h>

#include <cstdio>
#include <string>
#include <vector>

namespace uno::synthetic {
namespace {

constexpr std::size_t kMessageBytes = 256;

// libpng reports errors by longjmp: keep the state it may abandon plain.
struct PngErrors {
  char message[kMessageBytes] = {};
};

[[noreturn]] void on_error(png_structp png, png_const_charp message) {
  auto* errors = static_cast<PngErrors*>(png_get_error_ptr(png));
  std::snprintf(errors->message, sizeof errors->message, "%s", message);
  png_longjmp(png, 1);
}

void on_warning(png_structp /*png*/, png_const_charp /*message*/) {}

// The only frame a libpng longjmp lands in; rows are big-endian samples.
bool guarded_write(png_structp png, png_infop info, std::FILE* file, int width, int height, png_bytepp rows) {
  if (setjmp(png_jmpbuf(png))) return false;
  png_init_io(png, file);
  png_set_IHDR(png, info, static_cast<png_uint_32>(width), static_cast<png_uint_32>(height), 16, PNG_COLOR_TYPE_GRAY,
               PNG_INTERLACE_NONE, PNG_COMPRESSION_TYPE_DEFAULT, PNG_FILTER_TYPE_DEFAULT);
  png_write_info(png, info);
  png_write_image(png, rows);
  png_write_end(png, nullptr);
  return true;
}

}  // namespace

std::uint16_t depth_to_mm(float depth_m) {
  if (!(depth_m > 0.0f)) return 0;
  const double mm = static_cast<double>(depth_m) * 1000.0 + 0.5;
  if (mm >= kMaxDepthCodeMm) return kMaxDepthCodeMm;
  return static_cast<std::uint16_t>(mm < 1.0 ? 1.0 : mm);  // a hit never reads as "no surface"
}

Status write_depth_png_mm(const std::string& path, std::span<const float> depth_m, int width, int height) {
  const auto pixels = static_cast<std::size_t>(width) * static_cast<std::size_t>(height);
  if (width <= 0 || height <= 0 || depth_m.size() != pixels) {
    return usage_error(path + ": depth map size does not match " + std::to_string(width) + "x" + std::to_string(height));
  }
  std::vector<png_byte> bytes(pixels * 2);
  for (std::size_t i = 0; i < pixels; ++i) {
    const std::uint16_t mm = depth_to_mm(depth_m[i]);
    bytes[2 * i] = static_cast<png_byte>(mm >> 8);
    bytes[2 * i + 1] = static_cast<png_byte>(mm & 0xff);
  }
  std::vector<png_bytep> rows(static_cast<std::size_t>(height));
  for (int y = 0; y < height; ++y) rows[static_cast<std::size_t>(y)] = bytes.data() + static_cast<std::size_t>(y) * width * 2;

  std::FILE* file = std::fopen(path.c_str(), "wb");
  if (file == nullptr) return runtime_error(path + ": cannot open for writing");
  PngErrors errors;
  png_structp png = png_create_write_struct(PNG_LIBPNG_VER_STRING, &errors, on_error, on_warning);
  png_infop info = png != nullptr ? png_create_info_struct(png) : nullptr;
  const bool written = info != nullptr && guarded_write(png, info, file, width, height, rows.data());
  png_destroy_write_struct(&png, &info);
  const bool closed = std::fclose(file) == 0;
  if (!written) return runtime_error(path + ": PNG write failed: " + errors.message);
  if (!closed) return runtime_error(path + ": write failed (disk full?)");
  return ok_status();
}

}  // namespace uno::synthetic
