// Line-oriented text parsing for the calibration formats: whole-file
// reads, '#' comments, locale-independent numbers, "PATH:LINE: " prefixes.
#pragma once

#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "uno/result.hpp"

namespace uno::io {

// Calibration files are a few hundred bytes; anything this large is not one.
constexpr std::size_t kMaxCalibrationFileBytes = std::size_t{1} << 20;

Result<std::string> read_text_file(const std::string& path, std::size_t max_bytes);

struct TextLine {
  int number = 0;         // 1-based line number in the file
  std::string_view text;  // without the '#' comment, trimmed, never empty
};

// The lines that carry data: comments ('#' to the end of the line) and
// blank lines removed. Views point into `text`.
std::vector<TextLine> data_lines(std::string_view text);

// Every line, numbered from 1, with '\r' removed (for YAML key lookup).
std::vector<std::string_view> all_lines(std::string_view text);

std::string_view trim(std::string_view text);
std::vector<std::string_view> split_words(std::string_view text);

// Whole-token parses (no trailing junk), independent of the C locale.
bool parse_finite_double(std::string_view token, double* value);
bool parse_int(std::string_view token, int* value);

// "PATH:LINE: " when the line is known (> 0), else "PATH: ".
std::string location(const std::string& path, int line);

}  // namespace uno::io
