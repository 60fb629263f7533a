#include "io/calib_txt.hpp"

#include <cstddef>
#include <vector>

#include "io/text_lines.hpp"

namespace uno::io {
namespace {

constexpr std::string_view kIntrinsicsSyntax = "'fx fy cx cy [k1 k2 p1 p2 [k3]]'";
constexpr std::string_view kSizeSyntax = "'width height'";
constexpr std::size_t kPinholeValues = 4;
constexpr std::size_t kRadTanValues = 8;         // + k1 k2 p1 p2
constexpr std::size_t kRadTanWithK3Values = 9;  // + k3

Status parse_intrinsics(const std::string& path, const TextLine& line, CameraIntrinsics* k) {
  std::vector<double> values;
  for (std::string_view word : split_words(line.text)) {
    double value = 0;
    if (!parse_finite_double(word, &value)) {
      return input_error(location(path, line.number) + "expected " + std::string(kIntrinsicsSyntax) + ", got '" +
                         std::string(word) + "' (not a finite number)");
    }
    values.push_back(value);
  }
  if (values.size() != kPinholeValues && values.size() != kRadTanValues && values.size() != kRadTanWithK3Values) {
    return input_error(location(path, line.number) + "expected 4, 8 or 9 numbers " + std::string(kIntrinsicsSyntax) +
                       ", got " + std::to_string(values.size()));
  }
  k->fx = values[0];
  k->fy = values[1];
  k->cx = values[2];
  k->cy = values[3];
  for (std::size_t i = kPinholeValues; i < values.size(); ++i) k->dist[i - kPinholeValues] = values[i];
  k->type = radtan_or_pinhole(*k);
  return ok_status();
}

Status parse_size(const std::string& path, const TextLine& line, CameraIntrinsics* k) {
  const std::vector<std::string_view> words = split_words(line.text);
  if (words.size() != 2 || !parse_int(words[0], &k->width) || !parse_int(words[1], &k->height)) {
    return input_error(location(path, line.number) + "expected " + std::string(kSizeSyntax) + " (two integers), got '" +
                       std::string(line.text) + "'");
  }
  if (k->width <= 0 || k->height <= 0) {
    return input_error(location(path, line.number) + "image size must be positive, got '" + std::string(line.text) +
                       "'");
  }
  return ok_status();
}

}  // namespace

Result<ParsedCalibration> parse_calib_txt(const std::string& path, std::string_view text) {
  const std::vector<TextLine> lines = data_lines(text);
  if (lines.empty()) {
    return input_error(location(path, 0) + "no data lines; expected " + std::string(kIntrinsicsSyntax) + " then " +
                       std::string(kSizeSyntax));
  }
  ParsedCalibration parsed;
  parsed.intrinsics_line = lines[0].number;
  UNO_TRY(parse_intrinsics(path, lines[0], &parsed.intrinsics));
  if (lines.size() < 2) {
    return input_error(location(path, lines[0].number) + "missing the " + std::string(kSizeSyntax) +
                       " line after the intrinsics");
  }
  parsed.size_line = lines[1].number;
  UNO_TRY(parse_size(path, lines[1], &parsed.intrinsics));
  if (lines.size() > 2) {
    return input_error(location(path, lines[2].number) + "unexpected data after " + std::string(kSizeSyntax) + ": '" +
                       std::string(lines[2].text) + "' (comments start with '#')");
  }
  return parsed;
}

}  // namespace uno::io
