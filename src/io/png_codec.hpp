// PNG through libpng's row API. libpng reports errors by longjmp; every
// libpng call runs inside a small guard function whose frame holds no C++
// object with a destructor, and the guard turns the jump into a Status.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>
#include <vector>

#include "uno/image.hpp"
#include "uno/image_view.hpp"
#include "uno/result.hpp"

namespace uno::io {

// `file` is positioned at the PNG signature; `path` only names it in errors.
// 16-bit samples are taken as `sample_bits`-bit data (gray_conversion.hpp).
Status decode_png_gray(std::FILE* file, const std::string& path, int sample_bits, Image* gray);
// The bits a 16-bit PNG's samples hold: its sBIT chunk, else those of its
// largest sample (alpha aside) rounded up to even, 8..16. 16 for 8-bit PNG.
Status read_png_sample_bits(std::FILE* file, const std::string& path, int* sample_bits);
Status read_png_size(std::FILE* file, const std::string& path, int* width, int* height);
Status decode_png_u16(std::FILE* file, const std::string& path, std::vector<std::uint16_t>* values, int* width,
                      int* height);

Status encode_png_gray(const std::string& path, const ImageView& image);

}  // namespace uno::io
