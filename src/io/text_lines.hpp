// The one line-oriented text reader of uno's tools: whole-file reads,
// '#' comments, fields, locale-independent numbers, "PATH:LINE: " prefixes.
// Calibration files (io), dataset indexes (dataset) and trajectory files
// (eval) all read through it.
#pragma once

#include <cstddef>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "uno/result.hpp"

namespace uno::io {

// Calibration files are a few hundred bytes; anything this large is not one.
constexpr std::size_t kMaxCalibrationFileBytes = std::size_t{1} << 20;
// Dataset indexes and trajectories: a day of 200 Hz ground truth at
// ~150 bytes a line fits; the cap keeps a wrong path (an image, a device)
// from being read whole.
constexpr std::size_t kMaxDataFileBytes = std::size_t{1} << 28;

// kind names what the file should have been in the too-large message.
Result<std::string> read_text_file(const std::string& path, std::size_t max_bytes,
                                   const char* kind = "a calibration file");

struct TextLine {
  int number = 0;         // 1-based line number in the file
  std::string_view text;  // without the comment, trimmed, never empty
};

enum class Comments {
  kToEndOfLine,  // calibration files: '#' starts a comment anywhere in a line
  // data files (times.txt, rgb.txt, data.csv, trajectories): a line whose
  // first character other than blanks and commas is '#' is a comment, as is
  // one holding only blanks and commas; a '#' later in a line is data.
  kWholeLine,
};

// The lines that carry data: comments and blank lines removed. Views point
// into `text`.
std::vector<TextLine> data_lines(std::string_view text, Comments comments = Comments::kToEndOfLine);

// Every line, numbered from 1, with '\r' removed (for YAML key lookup).
std::vector<std::string_view> all_lines(std::string_view text);

std::string_view trim(std::string_view text);
// Words separated by blanks (calibration files).
std::vector<std::string_view> split_words(std::string_view text);
// Fields separated by blanks and/or commas (TUM lists, EuRoC CSV, KITTI
// poses) into out[0, out.size()); returns the true count, which may exceed
// out.size(): callers report it. No allocation.
int split_fields(std::string_view line, std::span<std::string_view> out);

// Whole-token parses, independent of the C locale: no blanks, no trailing
// characters, one leading '+' allowed (hand-written files carry it).
// Any double from_chars reads, "nan" and "inf" included.
bool parse_double(std::string_view token, double* value);
bool parse_finite_double(std::string_view token, double* value);
bool parse_int(std::string_view token, int* value);  // false when out of int's range

// "PATH:LINE: " when the line is known (> 0), else "PATH: ".
std::string location(const std::string& path, int line);

}  // namespace uno::io
