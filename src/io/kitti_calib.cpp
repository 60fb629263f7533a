#include "io/kitti_calib.hpp"

#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "io/text_lines.hpp"

namespace uno::io {
namespace {

constexpr std::string_view kLeftCameraKey = "P0:";
constexpr std::size_t kMatrixValues = 12;  // 3x4 row-major, also Tr
// KITTI writes the structural zeros and the one as exact "0.000000e+00" /
// "1.000000e+00"; anything else means the row is not a rectified P matrix.
constexpr double kStructuralTolerance = 1e-9;

using Row = std::array<double, kMatrixValues>;

// "NAME: v0 ... v11" -> values; the name is checked by the caller.
Status parse_matrix_line(const std::string& path, const TextLine& line, std::string_view* name, Row* row) {
  const std::vector<std::string_view> words = split_words(line.text);
  if (words.empty() || words[0].size() < 2 || words[0].back() != ':') {
    return input_error(location(path, line.number) + "expected 'NAME: 12 numbers', got '" + std::string(line.text) +
                       "'");
  }
  *name = words[0];
  if (words.size() != kMatrixValues + 1) {
    return input_error(location(path, line.number) + std::string(words[0]) + " expected 12 numbers, got " +
                       std::to_string(words.size() - 1));
  }
  for (std::size_t i = 0; i < kMatrixValues; ++i) {
    if (!parse_finite_double(words[i + 1], &(*row)[i])) {
      return input_error(location(path, line.number) + std::string(words[0]) + " expected 12 numbers, got '" +
                         std::string(words[i + 1]) + "' (not a finite number)");
    }
  }
  return ok_status();
}

bool near(double value, double expected) { return std::abs(value - expected) <= kStructuralTolerance; }

// P = [fx 0 cx tx; 0 fy cy ty; 0 0 1 tz]: no skew (uno's camera has none).
Status intrinsics_from_p0(const std::string& path, int line, const Row& p, CameraIntrinsics* k) {
  const bool rectified = near(p[1], 0) && near(p[4], 0) && near(p[8], 0) && near(p[9], 0) && near(p[10], 1);
  if (!rectified) {
    return input_error(location(path, line) +
                       "P0 is not a rectified projection [fx 0 cx tx; 0 fy cy ty; 0 0 1 tz] (skew or bad last row)");
  }
  k->type = CameraModelType::kPinhole;
  k->fx = p[0];
  k->cx = p[2];
  k->fy = p[5];
  k->cy = p[6];
  return ok_status();
}

}  // namespace

bool looks_like_kitti(std::string_view first_data_line) {
  return first_data_line.substr(0, kLeftCameraKey.size()) == kLeftCameraKey;
}

Result<ParsedCalibration> parse_kitti_calib(const std::string& path, std::string_view text) {
  ParsedCalibration parsed;
  bool have_p0 = false;
  for (const TextLine& line : data_lines(text)) {
    std::string_view name;
    Row row{};
    UNO_TRY(parse_matrix_line(path, line, &name, &row));
    if (name != kLeftCameraKey) continue;
    if (have_p0) return input_error(location(path, line.number) + "second P0 line");
    UNO_TRY(intrinsics_from_p0(path, line.number, row, &parsed.intrinsics));
    parsed.intrinsics_line = line.number;
    have_p0 = true;
  }
  if (!have_p0) return input_error(location(path, 0) + "no 'P0:' line (KITTI odometry calib.txt)");
  return parsed;
}

}  // namespace uno::io
