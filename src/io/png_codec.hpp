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
Status decode_png_gray(std::FILE* file, const std::string& path, Image* gray);
Status read_png_size(std::FILE* file, const std::string& path, int* width, int* height);
Status decode_png_u16(std::FILE* file, const std::string& path, std::vector<std::uint16_t>* values, int* width,
                      int* height);

Status encode_png_gray(const std::string& path, const ImageView& image);

}  // namespace uno::io
