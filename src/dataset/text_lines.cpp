#include "dataset/text_lines.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <fstream>
#include <utility>

namespace uno::dataset {
namespace {

constexpr std::string_view kBlanks = " \t\r\n\v\f";
constexpr std::string_view kFieldSeparators = " \t\r\n\v\f,";

std::string_view trim(std::string_view text) {
  const std::size_t begin = text.find_first_not_of(kBlanks);
  if (begin == std::string_view::npos) return {};
  const std::size_t end = text.find_last_not_of(kBlanks);
  return text.substr(begin, end - begin + 1);
}

}  // namespace

Result<std::vector<TextLine>> read_data_lines(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return input_error("missing file " + path.string());
  std::ifstream file(path);
  if (!file) return input_error("cannot open " + path.string());
  std::vector<TextLine> lines;
  std::string raw;
  for (int number = 1; std::getline(file, raw); ++number) {
    const std::string_view text = trim(raw);
    if (text.empty() || text.front() == '#') continue;
    lines.push_back({number, std::string(text)});
  }
  if (file.bad()) return input_error("error reading " + path.string());
  return lines;
}

std::vector<std::string_view> split_fields(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t pos = 0;
  while ((pos = line.find_first_not_of(kFieldSeparators, pos)) != std::string_view::npos) {
    const std::size_t end = std::min(line.find_first_of(kFieldSeparators, pos), line.size());
    fields.push_back(line.substr(pos, end - pos));
    pos = end;
  }
  return fields;
}

Result<double> parse_double(std::string_view text) {
  double value = 0.0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, value);
  if (error != std::errc() || stop != end || text.empty() || !std::isfinite(value)) {
    std::string message = "'";  // piecewise: GCC 12's -Wrestrict misfires on "'" + std::string
    message.append(text).append("' is not a finite number");
    return input_error(std::move(message));
  }
  return value;
}

std::string where(const std::filesystem::path& path, int line_number) {
  return path.string() + ":" + std::to_string(line_number);
}

}  // namespace uno::dataset
