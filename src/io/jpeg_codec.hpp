// JPEG through libjpeg(-turbo). Its fatal errors leave by longjmp from a
// custom error_exit; as for PNG, the jumps land only in small guard
// functions whose frames hold no C++ objects with destructors.
#pragma once

#include <cstdio>
#include <string>

#include "uno/image.hpp"
#include "uno/result.hpp"

namespace uno::io {

// Decodes as JCS_GRAYSCALE: for the usual YCbCr (and grey) files libjpeg
// keeps the Y channel as it is, so no colour arithmetic happens at all; for
// the rare RGB-coded files libjpeg applies its own fixed-point BT.601
// weights (integer tables, the same on every architecture). The integer
// IDCT (JDCT_ISLOW) is used: its SIMD and C versions are bit-exact.
Status decode_jpeg_gray(std::FILE* file, const std::string& path, Image* gray);

// Reads the markers up to the first scan, not the entropy-coded data.
Status read_jpeg_size(std::FILE* file, const std::string& path, int* width, int* height);

}  // namespace uno::io
