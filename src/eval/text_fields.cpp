#include "eval/text_fields.hpp"

#include <charconv>
#include <system_error>

namespace uno::eval {
namespace {

bool is_separator(char c) { return c == ' ' || c == '\t' || c == ',' || c == '\r' || c == '\n'; }

}  // namespace

bool is_data_line(std::string_view line) {
  for (const char c : line) {
    if (is_separator(c)) continue;
    return c != '#';
  }
  return false;
}

int split_fields(std::string_view line, std::string_view* out, int capacity) {
  int count = 0;
  std::size_t pos = 0;
  while (pos < line.size()) {
    while (pos < line.size() && is_separator(line[pos])) ++pos;
    if (pos == line.size()) break;
    const std::size_t begin = pos;
    while (pos < line.size() && !is_separator(line[pos])) ++pos;
    if (count < capacity) out[count] = line.substr(begin, pos - begin);
    ++count;
  }
  return count;
}

std::optional<double> parse_double_field(std::string_view field) {
  if (!field.empty() && field.front() == '+') field.remove_prefix(1);
  double value = 0.0;
  const char* end = field.data() + field.size();
  const auto [ptr, ec] = std::from_chars(field.data(), end, value);
  if (ec != std::errc() || ptr != end || field.empty()) return std::nullopt;
  return value;
}

}  // namespace uno::eval
