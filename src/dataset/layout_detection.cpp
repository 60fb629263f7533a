#include "dataset/layout_readers.hpp"

namespace uno::dataset {
namespace {

namespace fs = std::filesystem;

bool is_dir(const fs::path& path) {
  std::error_code ec;
  return fs::is_directory(path, ec);
}

bool is_file(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec);
}

}  // namespace

fs::path euroc_mav0_dir(const fs::path& dir) { return is_dir(dir / "mav0" / "cam0") ? dir / "mav0" : dir; }

std::optional<DatasetLayout> detect_layout(const fs::path& dir) {
  // EuRoC first: an ASL folder may carry other sensors' files beside mav0.
  if (is_dir(euroc_mav0_dir(dir) / "cam0")) return DatasetLayout::kEuroc;
  if (is_file(dir / "rgb.txt")) return DatasetLayout::kTum;
  if (is_dir(dir / "image_0")) return DatasetLayout::kKitti;
  if (is_dir(dir / "images")) return DatasetLayout::kShared;
  return std::nullopt;
}

std::string layout_markers() {
  return "mav0/cam0/ or cam0/ (euroc), rgb.txt (tum), image_0/ (kitti), images/ (shared)";
}

}  // namespace uno::dataset
