#include "io/partial_output.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <system_error>

namespace uno::io {
namespace {

constexpr const char* kPartialSuffix = ".partial";

// Data first, then the rename: after a power cut PATH is either the old
// file or the complete new one, never a new name on lost data.
void sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) return;
  (void)::fsync(fd);
  ::close(fd);
}

}  // namespace

std::string partial_path(const std::string& path) { return path + kPartialSuffix; }

Status publish_partial(const std::string& path) {
  namespace fs = std::filesystem;
  const std::string partial = partial_path(path);
  std::error_code ec;
  if (fs::is_directory(partial, ec)) {
    std::error_code removed;
    if (fs::is_directory(path, ec)) fs::remove_all(path, removed);
    if (removed) {
      return runtime_error("cannot replace " + path + ": " + removed.message() + " (the new output is in " + partial +
                           ")");
    }
  } else {
    sync_file(partial);
  }
  if (std::rename(partial.c_str(), path.c_str()) != 0) {
    return runtime_error("cannot rename " + partial + " to " + path + ": " + std::strerror(errno));
  }
  return ok_status();
}

std::string partial_kept_note(const std::string& path, const char* what) {
  namespace fs = std::filesystem;
  const std::string partial = partial_path(path);
  std::error_code ec;
  const bool kept = fs::is_directory(partial, ec) ? !fs::is_empty(partial, ec) : fs::file_size(partial, ec) > 0;
  if (!kept || ec) {
    fs::remove_all(partial, ec);
    return path + " was left as it was";
  }
  return path + " was left as it was; " + what + " written before the failure are in " + partial;
}

Status write_whole_file(const std::string& path, std::string_view bytes, const std::string& what) {
  const std::string partial = partial_path(path);
  std::FILE* file = std::fopen(partial.c_str(), "wb");
  if (file == nullptr)
    return usage_error(what + ": cannot write '" + path + "' (opening '" + partial + "'): " + std::strerror(errno));
  const bool written = std::fwrite(bytes.data(), 1, bytes.size(), file) == bytes.size();
  const int saved_errno = errno;
  if (std::fclose(file) != 0 || !written) {
    std::remove(partial.c_str());
    return runtime_error(what + ": writing '" + partial + "' failed: " + std::strerror(written ? errno : saved_errno) +
                         "; " + path + " was left as it was");
  }
  return publish_partial(path);
}

}  // namespace uno::io
