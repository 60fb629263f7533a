// CFile: an owned C stdio stream, for the C codecs (libpng, libjpeg) that
// read and write through FILE*.
#pragma once

#include <cstdio>
#include <memory>
#include <string>

#include "uno/result.hpp"

namespace uno::io {

struct FileCloser {
  void operator()(std::FILE* file) const { std::fclose(file); }
};
using CFile = std::unique_ptr<std::FILE, FileCloser>;

// Opens for binary reading; a missing or unreadable file is kInput naming it.
Result<CFile> open_for_reading(const std::string& path);

// Opens for binary writing (truncates); failure is kRuntime naming the file.
Result<CFile> open_for_writing(const std::string& path);

}  // namespace uno::io
