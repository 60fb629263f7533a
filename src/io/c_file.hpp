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

// What keeps `path` (symbolic links followed) from being a regular file,
// for the messages of inputs that must be one (a calibration, a
// configuration): "no such file", "is a directory", "is a FIFO, not a
// regular file", ...; empty when it is one. Checked before opening: a FIFO
// blocks the open until something writes to it, /dev/null reads as an
// empty file, and a directory opens under glibc.
std::string regular_file_problem(const std::string& path);

// Opens for binary writing (truncates); failure is kRuntime naming the file.
Result<CFile> open_for_writing(const std::string& path);

}  // namespace uno::io
