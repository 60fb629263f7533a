// One reader per dataset layout, and the detection that picks one. A
// layout is recognised by its marker (images/, rgb.txt, mav0/cam0/,
// image_0/); its reader then reports whatever else is missing by name.
#pragma once

#include <filesystem>
#include <optional>
#include <string>

#include "uno/result.hpp"
#include "uno/tools/dataset.hpp"

namespace uno::dataset {

std::optional<DatasetLayout> detect_layout(const std::filesystem::path& dir);

// What detect_layout looks for, for the "no layout recognised" error.
std::string layout_markers();

// EuRoC's mav0 folder: DIR/mav0 for the ASL root, or DIR itself.
std::filesystem::path euroc_mav0_dir(const std::filesystem::path& dir);

Result<Dataset> open_shared_layout(const std::filesystem::path& dir, const DatasetOptions& options);
Result<Dataset> open_tum_layout(const std::filesystem::path& dir, const DatasetOptions& options);
Result<Dataset> open_euroc_layout(const std::filesystem::path& dir, const DatasetOptions& options);
Result<Dataset> open_kitti_layout(const std::filesystem::path& dir, const DatasetOptions& options);

}  // namespace uno::dataset
