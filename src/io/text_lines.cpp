#include "io/text_lines.hpp"

#include <charconv>
#include <cmath>
#include <system_error>

#include "io/c_file.hpp"

namespace uno::io {
namespace {

constexpr std::string_view kBlanks = " \t\r\n\v\f";
constexpr std::string_view kFieldSeparators = " \t\r\n\v\f,";

// from_chars rejects a leading '+', which hand-written files do contain.
std::string_view drop_plus_sign(std::string_view token) {
  if (token.size() > 1 && token[0] == '+' && token[1] != '-') token.remove_prefix(1);
  return token;
}

template <typename Number>
bool parse_whole(std::string_view token, Number* value) {
  token = drop_plus_sign(token);
  const char* end = token.data() + token.size();
  const auto [ptr, ec] = std::from_chars(token.data(), end, *value);
  return ec == std::errc{} && ptr == end && !token.empty();
}

// Calls take(token) for each run of characters not in separators, in order.
template <typename Take>
void for_each_token(std::string_view text, std::string_view separators, Take&& take) {
  std::size_t pos = 0;
  while ((pos = text.find_first_not_of(separators, pos)) != std::string_view::npos) {
    std::size_t end = text.find_first_of(separators, pos);
    if (end == std::string_view::npos) end = text.size();
    take(text.substr(pos, end - pos));
    pos = end;
  }
}

std::string_view strip_comment(std::string_view line, Comments comments) {
  if (comments == Comments::kToEndOfLine) {
    if (const std::size_t hash = line.find('#'); hash != std::string_view::npos) line = line.substr(0, hash);
    return trim(line);
  }
  const std::size_t first = line.find_first_not_of(kFieldSeparators);
  if (first == std::string_view::npos || line[first] == '#') return {};
  return trim(line);
}

}  // namespace

Result<std::string> read_text_file(const std::string& path, std::size_t max_bytes, const char* kind) {
  auto file = open_for_reading(path);
  if (!file.ok()) return file.error();
  std::string text;
  char buffer[4096];
  std::size_t count = 0;
  while ((count = std::fread(buffer, 1, sizeof buffer, file->get())) > 0) {
    text.append(buffer, count);
    if (text.size() > max_bytes) {
      return input_error(path + ": larger than " + std::to_string(max_bytes) + " bytes, not " + kind);
    }
  }
  if (std::ferror(file->get()) != 0) return input_error(path + ": read error");
  return text;
}

std::string_view trim(std::string_view text) {
  const std::size_t first = text.find_first_not_of(kBlanks);
  if (first == std::string_view::npos) return {};
  const std::size_t last = text.find_last_not_of(kBlanks);
  return text.substr(first, last - first + 1);
}

std::vector<std::string_view> all_lines(std::string_view text) {
  std::vector<std::string_view> lines;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t end = text.find('\n', start);
    if (end == std::string_view::npos) end = text.size();
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    lines.push_back(line);
    if (end == text.size()) break;
    start = end + 1;
  }
  return lines;
}

std::vector<TextLine> data_lines(std::string_view text, Comments comments) {
  std::vector<TextLine> lines;
  const std::vector<std::string_view> raw = all_lines(text);
  for (std::size_t i = 0; i < raw.size(); ++i) {
    const std::string_view line = strip_comment(raw[i], comments);
    if (!line.empty()) lines.push_back({static_cast<int>(i + 1), line});
  }
  return lines;
}

std::vector<std::string_view> split_words(std::string_view text) {
  std::vector<std::string_view> words;
  for_each_token(text, kBlanks, [&](std::string_view word) { words.push_back(word); });
  return words;
}

int split_fields(std::string_view line, std::span<std::string_view> out) {
  std::size_t count = 0;
  for_each_token(line, kFieldSeparators, [&](std::string_view field) {
    if (count < out.size()) out[count] = field;
    ++count;
  });
  return static_cast<int>(count);
}

bool parse_double(std::string_view token, double* value) { return parse_whole(token, value); }

bool parse_finite_double(std::string_view token, double* value) {
  return parse_whole(token, value) && std::isfinite(*value);
}

bool parse_int(std::string_view token, int* value) { return parse_whole(token, value); }

std::string location(const std::string& path, int line) {
  if (line > 0) return path + ":" + std::to_string(line) + ": ";
  return path + ": ";
}

}  // namespace uno::io
