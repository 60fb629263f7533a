// The plain calib.txt of ../shared/data: '#' comments, then
//   fx fy cx cy [k1 k2 p1 p2 [k3]]    (zeros or nothing: no distortion)
//   width height
#pragma once

#include <string>
#include <string_view>

#include "io/parsed_calibration.hpp"
#include "uno/result.hpp"

namespace uno::io {

Result<ParsedCalibration> parse_calib_txt(const std::string& path, std::string_view text);

}  // namespace uno::io
