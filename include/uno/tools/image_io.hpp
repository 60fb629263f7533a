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
// 16-bit samples keep their most significant byte.
Status read_gray_image(const std::string& path, Image* gray);

// The same, with a 16-bit PNG's samples taken as `sample_bits`-bit data
// (8..16): value >> (sample_bits - 8), saturated at 255. 8-bit images and
// JPEG are unaffected.
Status read_gray_image(const std::string& path, Image* gray, int sample_bits);

// The bits a 16-bit PNG's samples hold, for read_gray_image: its sBIT
// chunk if it has one, else the bit width of its largest sample (alpha
// left out) rounded up to an even count (10, 12, 14: sensor depths), in
// 8..16. 16 for 8-bit PNG and JPEG (nothing to scale). See
// src/io/README.md, "16-bit images".
Result<int> read_sample_bits(const std::string& path);

// Reads only the header: width and height.
Status read_image_size(const std::string& path, int* width, int* height);

// 16-bit single-channel PNG (depth maps), row-major, width * height values.
Status read_u16_png(const std::string& path, std::vector<std::uint16_t>* values, int* width, int* height);

// 8-bit grey PNG writer (debug output, synthetic sequences on disk).
Status write_gray_png(const std::string& path, const ImageView& image);

}  // namespace uno
