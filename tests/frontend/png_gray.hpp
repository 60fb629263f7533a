// Minimal 8-bit grey PNG reader for the front-end's real-data tests (libpng
// simplified API), so these tests do not depend on the io area.
#pragma once

#include <png.h>

#include <cstring>
#include <string>

#include "uno/image.hpp"

namespace uno::test {

inline bool read_png_gray(const std::string& path, Image* out) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0) return false;
  png.format = PNG_FORMAT_GRAY;
  out->resize(static_cast<int>(png.width), static_cast<int>(png.height));
  const bool ok = png_image_finish_read(&png, nullptr, out->data(), static_cast<png_int_32>(png.width), nullptr) != 0;
  png_image_free(&png);
  return ok;
}

}  // namespace uno::test
