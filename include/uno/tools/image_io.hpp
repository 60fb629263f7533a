// Image files: PNG (libpng) and JPEG (libjpeg-turbo), detected by their
// magic bytes, not by the file name. Colour is converted to grey with the
// integer BT.601 weights (the same on every architecture).
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "uno/image.hpp"
#include "uno/result.hpp"

namespace uno {

// Decodes into `gray`, reusing its storage when the size is unchanged. On
// failure `gray` is left empty (0x0, storage kept), never half-decoded.
Status read_gray_image(const std::string& path, Image* gray);

// Reads only the header: width and height.
Status read_image_size(const std::string& path, int* width, int* height);

// 16-bit single-channel PNG (depth maps), row-major, width * height values.
Status read_u16_png(const std::string& path, std::vector<std::uint16_t>* values, int* width, int* height);

// 8-bit grey PNG writer (debug output, synthetic sequences on disk).
Status write_gray_png(const std::string& path, const ImageView& image);

}  // namespace uno
