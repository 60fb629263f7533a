#include "io/yaml_file.hpp"

#include <cctype>
#include <cstddef>
#include <exception>

#include "io/text_lines.hpp"

namespace uno::io {
namespace {

constexpr std::string_view kOpenCvYamlHeader = "%YAML:1.0";
constexpr std::string_view kYamlDirective = "%YAML";
// Two spaces, the indentation step every one of these writers uses.
constexpr std::string_view kSequenceShift = "  ";

std::size_t indentation(std::string_view line) {
  const std::size_t first = line.find_first_not_of(' ');
  return first == std::string_view::npos ? line.size() : first;
}

bool is_blank_or_comment(std::string_view line) {
  const std::string_view content = trim(line);
  return content.empty() || content.front() == '#';
}

bool is_sequence_item(std::string_view content) {
  return content == "-" || content.substr(0, 2) == "- ";
}

// "key:" with its value on the following lines (a comment may follow).
bool opens_block(std::string_view content) {
  if (const std::size_t comment = content.find(" #"); comment != std::string_view::npos) {
    content = content.substr(0, comment);
  }
  content = trim(content);
  return content.size() > 1 && content.back() == ':' && !is_sequence_item(content);
}

// Indents sequences that sit level with their key (PyYAML's default) by
// one step, together with anything nested deeper inside their items.
void shift_flush_sequences(const std::vector<std::string_view>& lines, std::string* out) {
  constexpr std::size_t kNone = std::string_view::npos;
  std::size_t block_key_indent = kNone;  // indentation of the last "key:" line
  std::size_t shifted_indent = kNone;    // indentation of the sequence being shifted
  for (std::string_view line : lines) {
    bool shift = false;
    if (!is_blank_or_comment(line)) {
      const std::size_t indent = indentation(line);
      const std::string_view content = line.substr(indent);
      if (shifted_indent != kNone && (indent > shifted_indent || (indent == shifted_indent && is_sequence_item(content)))) {
        shift = true;
      } else if (is_sequence_item(content) && indent == block_key_indent) {
        shifted_indent = indent;
        shift = true;
      } else {
        shifted_indent = kNone;
        block_key_indent = opens_block(content) ? indent : kNone;
      }
    }
    if (shift) out->append(kSequenceShift);
    out->append(line);
    out->push_back('\n');
  }
}

// OpenCV 4 reports parse errors as "...(LINE): reason..." in what().
// Returns the line (0 if absent) and the reason.
int parse_error_line(std::string_view what, std::string* reason) {
  for (std::size_t open = what.find('('); open != std::string_view::npos; open = what.find('(', open + 1)) {
    std::size_t pos = open + 1;
    int line = 0;
    while (pos < what.size() && std::isdigit(static_cast<unsigned char>(what[pos])) != 0) {
      line = line * 10 + (what[pos] - '0');
      ++pos;
    }
    if (pos == open + 1 || what.substr(pos, 3) != "): ") continue;
    std::string_view rest = what.substr(pos + 3);
    rest = rest.substr(0, rest.find_first_of("'\n"));
    *reason = std::string(trim(rest));
    return line;
  }
  *reason = std::string(trim(what));
  return 0;
}

// OpenCV 4.6's parser loops forever on some malformed documents (the
// fuzzers found four: tests/fuzz/README.md). All carry what no calibration
// or configuration file needs, so such text is refused before it gets
// there: a '%' line other than a leading %YAML directive, a document
// marker ("---" or "...") anywhere but alone before the first key, and a
// line that starts with '-' but is neither a sequence item nor a number
// ("-x", "--").
// Returns the 1-based line of the first such line, 0 if none.
// "- item" or a negative number continuing a flow sequence ("-0.02,").
bool starts_item_or_number(std::string_view content) {
  const char c = content[1];
  return c == ' ' || c == '.' || std::isdigit(static_cast<unsigned char>(c)) != 0;
}

std::size_t unsupported_line(const std::vector<std::string_view>& lines) {
  bool content_seen = false;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    const std::string_view content = trim(lines[i]);
    if (content.empty() || content.front() == '#') continue;
    const bool directive = content.front() == '%';
    const bool marker = content.substr(0, 3) == "---" || content.substr(0, 3) == "...";
    if (directive && (i != 0 || content.substr(0, kYamlDirective.size()) != kYamlDirective)) return i + 1;
    if (marker && (content_seen || (content != "---" && content.substr(0, 4) != "--- "))) return i + 1;
    if (!marker && content.front() == '-' && content.size() > 1 && !starts_item_or_number(content)) return i + 1;
    content_seen = content_seen || (!directive && !marker);
  }
  return 0;
}

// Prepares text for cv::FileStorage (see yaml_file.hpp).
std::string normalize_yaml_for_opencv(std::string_view text, int* lines_prepended) {
  std::vector<std::string_view> lines = all_lines(text);
  std::string out;
  out.reserve(text.size() + text.size() / 4 + kOpenCvYamlHeader.size() + 1);
  *lines_prepended = 0;
  if (!lines.empty() && lines[0].substr(0, kYamlDirective.size()) == kYamlDirective) {
    lines[0] = kOpenCvYamlHeader;  // same line, OpenCV's spelling
  } else {
    out.append(kOpenCvYamlHeader);
    out.push_back('\n');
    *lines_prepended = 1;
  }
  shift_flush_sequences(lines, &out);
  return out;
}

}  // namespace

Status YamlFile::parse(const std::string& path, std::string text) {
  path_ = path;
  text_ = std::move(text);
  lines_ = all_lines(text_);
  if (const std::size_t line = unsupported_line(lines_); line != 0) {
    return input_error(location(path, static_cast<int>(line)) +
                       "unsupported YAML: a '%' directive other than a leading %YAML, a second document marker, "
                       "or a '-' that starts no sequence item");
  }
  int lines_prepended = 0;
  const std::string prepared = normalize_yaml_for_opencv(text_, &lines_prepended);
  try {
    if (!storage_.open(prepared, cv::FileStorage::READ | cv::FileStorage::MEMORY | cv::FileStorage::FORMAT_YAML)) {
      return input_error(location(path, 0) + "not a readable YAML file");
    }
  } catch (const cv::Exception& e) {
    std::string reason;
    const int line = parse_error_line(e.what(), &reason);
    return input_error(location(path, line > lines_prepended ? line - lines_prepended : 0) +
                       "YAML syntax error: " + reason);
  } catch (const std::exception& e) {
    return input_error(location(path, 0) + "YAML parse failed: " + e.what());
  }
  return ok_status();
}

int YamlFile::line_of_key(std::string_view key, int parent_line) const {
  const std::size_t first = parent_line > 0 ? static_cast<std::size_t>(parent_line) : 0;
  const std::size_t parent_indent = parent_line > 0 ? indentation(lines_[first - 1]) : 0;
  for (std::size_t i = first; i < lines_.size(); ++i) {
    const std::string_view line = lines_[i];
    if (is_blank_or_comment(line)) continue;
    const std::size_t indent = indentation(line);
    if (parent_line > 0 && indent <= parent_indent) break;  // left the parent's block
    if (parent_line == 0 && indent != 0) continue;          // top-level keys only
    const std::string_view content = line.substr(indent);
    if (content.size() > key.size() && content.substr(0, key.size()) == key && content[key.size()] == ':') {
      return static_cast<int>(i + 1);
    }
  }
  return 0;
}

}  // namespace uno::io
