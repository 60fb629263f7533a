// KITTI odometry calib.txt: "P0: 12 numbers" (row-major 3x4 projection of
// the rectified left grey camera), then P1..P3 and Tr. Rectified means no
// distortion; the file has no image size.
#pragma once

#include <string>
#include <string_view>

#include "io/parsed_calibration.hpp"
#include "uno/result.hpp"

namespace uno::io {

// True when the first data line starts with "P0:".
bool looks_like_kitti(std::string_view first_data_line);

Result<ParsedCalibration> parse_kitti_calib(const std::string& path, std::string_view text);

}  // namespace uno::io
