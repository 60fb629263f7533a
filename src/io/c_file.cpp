#include "io/c_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>

namespace uno::io {

Result<CFile> open_for_reading(const std::string& path) {
  CFile file(std::fopen(path.c_str(), "rb"));
  if (!file) {
    const int err = errno;
    if (err == ENOENT) return input_error(path + ": no such file");
    return input_error(path + ": cannot open for reading (" + std::strerror(err) + ")");
  }
  // fopen() succeeds on a directory under glibc and reading it fails later
  // with a confusing "truncated"; fstat on the open stream costs no
  // allocation (this runs once per replayed frame).
  struct stat info {};
  if (fstat(fileno(file.get()), &info) == 0 && S_ISDIR(info.st_mode)) {
    return input_error(path + ": is a directory, not a file");
  }
  return file;
}

Result<CFile> open_for_writing(const std::string& path) {
  CFile file(std::fopen(path.c_str(), "wb"));
  if (!file) {
    const int err = errno;
    return runtime_error(path + ": cannot open for writing (" + std::strerror(err) + ")");
  }
  return file;
}

}  // namespace uno::io
