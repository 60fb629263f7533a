// Which codec a file needs, decided by its first bytes (never by its name:
// datasets store JPEG data under .png names and the other way round).
#pragma once

#include <cstdio>
#include <string>

#include "uno/result.hpp"

namespace uno::io {

enum class ImageFormat { kPng, kJpeg };

// Reads the magic bytes and rewinds the stream to its start, so that the
// codec sees the whole file. Empty, short or foreign files are kInput.
Result<ImageFormat> sniff_image_format(std::FILE* file, const std::string& path);

}  // namespace uno::io
