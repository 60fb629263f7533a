// The image files of a folder in file-name order: how the shared layout
// and KITTI's image_0/ pair images with the lines of times.txt.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "uno/result.hpp"

namespace uno::dataset {

// Regular files named *.png, *.jpg or *.jpeg (any case) directly inside
// dir, in natural file-name order; other files are ignored. A missing
// folder or one without images is a kInput error naming it.
//
// Natural order compares runs of digits as numbers, so 2.png comes before
// 10.png (byte-wise, 0.png ... 39.png came out 0, 1, 10, 11, ...: frames
// scrambled). For names whose numbers all have the same width (000009.png,
// EuRoC's nanosecond stamps) it is the byte-wise order, unchanged.
Result<std::vector<std::string>> list_image_files(const std::filesystem::path& dir);

// The order of list_image_files: true when file name `a` comes before `b`.
// Equal numbers written differently (7 and 007) fall back to byte order.
bool natural_name_less(std::string_view a, std::string_view b);

}  // namespace uno::dataset
