#include "dataset/image_folder.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <string_view>

namespace uno::dataset {
namespace {

constexpr std::array<std::string_view, 3> kImageExtensions = {".png", ".jpg", ".jpeg"};

bool has_image_extension(const std::filesystem::path& file) {
  std::string extension = file.extension().string();
  std::transform(extension.begin(), extension.end(), extension.begin(),
                 [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return std::find(kImageExtensions.begin(), kImageExtensions.end(), extension) != kImageExtensions.end();
}

}  // namespace

Result<std::vector<std::string>> list_image_files(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return input_error("missing image folder " + dir.string());
  std::vector<std::filesystem::path> files;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec) && has_image_extension(it->path())) files.push_back(it->path());
  }
  if (ec) return input_error("cannot list " + dir.string() + ": " + ec.message());
  if (files.empty()) return input_error("no images (*.png, *.jpg, *.jpeg) in " + dir.string());
  std::sort(files.begin(), files.end(),
            [](const auto& a, const auto& b) { return a.filename().string() < b.filename().string(); });
  std::vector<std::string> paths;
  paths.reserve(files.size());
  for (const auto& file : files) paths.push_back(file.string());
  return paths;
}

}  // namespace uno::dataset
