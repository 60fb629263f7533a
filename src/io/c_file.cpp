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

std::string regular_file_problem(const std::string& path) {
  struct stat info {};
  if (::stat(path.c_str(), &info) != 0) {
    return errno == ENOENT ? "no such file" : std::string("cannot be read (") + std::strerror(errno) + ")";
  }
  const mode_t type = info.st_mode & S_IFMT;
  if (type == S_IFREG) return {};
  if (type == S_IFDIR) return "is a directory";
  const char* kind = type == S_IFIFO    ? "a FIFO"
                     : type == S_IFCHR  ? "a character device"
                     : type == S_IFBLK  ? "a block device"
                     : type == S_IFSOCK ? "a socket"
                                        : "something";
  return std::string("is ") + kind + ", not a regular file";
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
