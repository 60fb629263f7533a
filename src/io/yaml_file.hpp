// YAML calibration files through OpenCV core's cv::FileStorage, with the
// two things its parser cannot read smoothed over first:
//   - a missing "%YAML:1.0" header (Kalibr and ROS write none; standard
//     "%YAML 1.x" headers are spelled differently),
//   - block sequences indented level with their key, as PyYAML (Kalibr)
//     writes them ("T_cam_imu:\n- [..]"), which it calls bad indentation.
// Neither change moves a line, so line numbers in messages are the file's.
// cv::FileStorage throws on syntax errors; parse() is the boundary that
// turns the exception into a Status (calibration is configuration time,
// never the real-time path).
#pragma once

#include <string>
#include <string_view>
#include <vector>

#include <opencv2/core.hpp>

#include "uno/result.hpp"

namespace uno::io {

class YamlFile {
 public:
  YamlFile() = default;
  YamlFile(const YamlFile&) = delete;
  YamlFile& operator=(const YamlFile&) = delete;

  // kInput "PATH:LINE: YAML syntax error: ..." when the text does not parse.
  Status parse(const std::string& path, std::string text);

  cv::FileNode root() const { return storage_.root(); }
  const std::string& path() const { return path_; }

  // 1-based line of "key:" inside the block whose key is on parent_line
  // (0: the top level); 0 when it cannot be found.
  int line_of_key(std::string_view key, int parent_line) const;

 private:
  std::string path_;
  std::string text_;                     // as read, for line lookups
  std::vector<std::string_view> lines_;  // views into text_
  cv::FileStorage storage_;
};

}  // namespace uno::io
