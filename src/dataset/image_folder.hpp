// The image files of a folder in file-name order: how the shared layout
// and KITTI's image_0/ pair images with the lines of times.txt.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "uno/result.hpp"

namespace uno::dataset {

// Regular files named *.png, *.jpg or *.jpeg (any case) directly inside
// dir, sorted byte-wise by file name; other files are ignored. A missing
// folder or one without images is a kInput error naming it.
Result<std::vector<std::string>> list_image_files(const std::filesystem::path& dir);

}  // namespace uno::dataset
