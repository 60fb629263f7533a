// The data lines of a small dataset text file (times.txt, rgb.txt,
// data.csv): read once at open time, comments and blank lines dropped,
// each line keeping its 1-based number so that errors can point at it.
#pragma once

#include <filesystem>
#include <string>
#include <string_view>
#include <vector>

#include "uno/result.hpp"

namespace uno::dataset {

struct TextLine {
  int number = 0;    // 1-based line number in the file
  std::string text;  // without the line ending and surrounding blanks
};

// Lines whose first non-blank character is '#' are comments. A missing or
// unreadable file is a kInput error naming it.
Result<std::vector<TextLine>> read_data_lines(const std::filesystem::path& path);

// Fields separated by blanks and/or commas (TUM lists and EuRoC CSV alike);
// the views point into `line`.
std::vector<std::string_view> split_fields(std::string_view line);

Result<double> parse_double(std::string_view text);

// "path:line" for messages.
std::string where(const std::filesystem::path& path, int line_number);

}  // namespace uno::dataset
