#include "uno/tools/dataset.hpp"

#include <filesystem>

#include "dataset/dataset_parts.hpp"
#include "dataset/layout_readers.hpp"

namespace uno {

const char* to_string(DatasetLayout layout) {
  switch (layout) {
    case DatasetLayout::kShared: return "shared";
    case DatasetLayout::kTum: return "tum";
    case DatasetLayout::kEuroc: return "euroc";
    case DatasetLayout::kKitti: return "kitti";
  }
  return "?";
}

Result<Dataset> open_dataset(const std::string& dir, const DatasetOptions& options) {
  const std::filesystem::path folder = dataset::normalized_dir(dir);
  std::error_code ec;
  if (!std::filesystem::exists(folder, ec)) return input_error("dataset folder " + dir + " does not exist");
  if (!std::filesystem::is_directory(folder, ec)) return input_error(dir + " is not a dataset folder (not a directory)");
  const auto layout = dataset::detect_layout(folder);
  if (!layout) {
    return input_error("no dataset layout recognised in " + folder.string() + ": looked for " +
                       dataset::layout_markers());
  }
  switch (*layout) {
    case DatasetLayout::kShared: return dataset::open_shared_layout(folder, options);
    case DatasetLayout::kTum: return dataset::open_tum_layout(folder, options);
    case DatasetLayout::kEuroc: return dataset::open_euroc_layout(folder, options);
    case DatasetLayout::kKitti: return dataset::open_kitti_layout(folder, options);
  }
  return runtime_error("unhandled dataset layout");
}

bool looks_like_dataset(const std::string& dir) {
  const std::filesystem::path folder = dataset::normalized_dir(dir);
  std::error_code ec;
  return std::filesystem::is_directory(folder, ec) && dataset::detect_layout(folder).has_value();
}

}  // namespace uno
