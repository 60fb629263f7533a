// load_calibration: read the text, recognise the format from its content,
// parse, then apply the size hint and let Camera::create validate.
#include "uno/tools/calibration_io.hpp"

#include <string_view>
#include <vector>

#include "io/c_file.hpp"
#include "io/calib_txt.hpp"
#include "io/kitti_calib.hpp"
#include "io/text_lines.hpp"
#include "io/yaml_calibration.hpp"

namespace uno {
namespace {

enum class CalibrationFormat { kCalibTxt, kKitti, kYaml };

// Decided on the first data line: a YAML directive or document marker, a
// KITTI "P0:" row, a "key:" (YAML without header, as Kalibr and ROS write),
// or else numbers (calib.txt, whose parser reports what it found instead).
CalibrationFormat detect_format(std::string_view text) {
  const std::vector<io::TextLine> lines = io::data_lines(text);
  if (lines.empty()) return CalibrationFormat::kCalibTxt;
  const std::string_view first = lines[0].text;
  if (first.front() == '%' || first.substr(0, 3) == "---") return CalibrationFormat::kYaml;
  if (io::looks_like_kitti(first)) return CalibrationFormat::kKitti;
  const std::vector<std::string_view> words = io::split_words(first);
  if (words[0].find(':') != std::string_view::npos) return CalibrationFormat::kYaml;
  return CalibrationFormat::kCalibTxt;
}

Result<io::ParsedCalibration> parse_by_content(const std::string& path, std::string_view text) {
  switch (detect_format(text)) {
    case CalibrationFormat::kKitti: return io::parse_kitti_calib(path, text);
    case CalibrationFormat::kYaml: return io::parse_yaml_calibration(path, text);
    case CalibrationFormat::kCalibTxt: break;
  }
  return io::parse_calib_txt(path, text);
}

std::string size_text(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

Result<Camera> build_camera(const std::string& path, io::ParsedCalibration parsed,
                            const std::optional<ImageSize>& size_hint) {
  CameraIntrinsics& k = parsed.intrinsics;
  const bool file_has_size = k.width != 0 || k.height != 0;
  if (!file_has_size) {
    if (!size_hint) {
      return input_error(io::location(path, parsed.intrinsics_line) +
                         "the file carries no image size (KITTI calib.txt); pass the size of the images");
    }
    k.width = size_hint->width;
    k.height = size_hint->height;
  } else if (size_hint && (size_hint->width != k.width || size_hint->height != k.height)) {
    return input_error(io::location(path, parsed.size_line) + "calibration is for " + size_text(k.width, k.height) +
                       " images, but the images are " + size_text(size_hint->width, size_hint->height));
  }
  auto camera = Camera::create(k);
  if (!camera.ok()) {
    return input_error(io::location(path, parsed.intrinsics_line) + "invalid camera: " + camera.error().message);
  }
  return camera;
}

}  // namespace

Result<Camera> load_calibration(const std::string& path, std::optional<ImageSize> size_hint) {
  if (const std::string why = io::regular_file_problem(path); !why.empty()) {
    return input_error(path + ": " + why + " (a calibration file is read whole)");
  }
  auto text = io::read_text_file(path, io::kMaxCalibrationFileBytes);
  if (!text.ok()) return text.error();
  auto parsed = parse_by_content(path, *text);
  if (!parsed.ok()) return parsed.error();
  return build_camera(path, std::move(*parsed), size_hint);
}

}  // namespace uno
