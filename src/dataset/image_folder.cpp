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

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// The digit run starting at `at`, without its leading zeros; `at` moves past it.
std::string_view digit_run(std::string_view text, std::size_t& at) {
  const std::size_t start = at;
  while (at < text.size() && is_digit(text[at])) ++at;
  std::string_view run = text.substr(start, at - start);
  while (run.size() > 1 && run.front() == '0') run.remove_prefix(1);
  return run;
}

}  // namespace

bool natural_name_less(std::string_view a, std::string_view b) {
  std::size_t i = 0;
  std::size_t j = 0;
  while (i < a.size() && j < b.size()) {
    if (is_digit(a[i]) && is_digit(b[j])) {
      const std::string_view x = digit_run(a, i);
      const std::string_view y = digit_run(b, j);
      // Without leading zeros the shorter run is the smaller number.
      if (x.size() != y.size()) return x.size() < y.size();
      if (x != y) return x < y;
      continue;
    }
    if (a[i] != b[j]) return static_cast<unsigned char>(a[i]) < static_cast<unsigned char>(b[j]);
    ++i;
    ++j;
  }
  if (i < a.size() || j < b.size()) return i == a.size();  // a prefix comes first
  return a < b;
}

Result<std::vector<std::string>> list_image_files(const std::filesystem::path& dir) {
  std::error_code ec;
  if (!std::filesystem::is_directory(dir, ec)) return input_error("missing image folder " + dir.string());
  std::vector<std::filesystem::path> files;
  for (std::filesystem::directory_iterator it(dir, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_regular_file(ec) && has_image_extension(it->path())) files.push_back(it->path());
  }
  if (ec) return input_error("cannot list " + dir.string() + ": " + ec.message());
  if (files.empty()) return input_error("no images (*.png, *.jpg, *.jpeg) in " + dir.string());
  std::sort(files.begin(), files.end(), [](const auto& a, const auto& b) {
    return natural_name_less(a.filename().string(), b.filename().string());
  });
  std::vector<std::string> paths;
  paths.reserve(files.size());
  for (const auto& file : files) paths.push_back(file.string());
  return paths;
}

}  // namespace uno::dataset
