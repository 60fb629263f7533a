#include "dataset/times_file.hpp"

#include <array>
#include <string_view>

#include "dataset/decimal_time.hpp"
#include "io/text_lines.hpp"

namespace uno::dataset {

Status check_increasing(TimeNs previous_t_ns, TimeNs t_ns, const std::filesystem::path& path, int line_number) {
  if (t_ns > previous_t_ns) return ok_status();
  return input_error(io::location(path.string(), line_number) + "time " + format_seconds(t_ns) +
                     " s does not come after the previous line's " + format_seconds(previous_t_ns) +
                     " s (times must strictly increase)");
}

Result<std::string> read_index_text(const std::filesystem::path& path) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(path, ec)) return input_error("missing file " + path.string());
  return io::read_text_file(path.string(), io::kMaxDataFileBytes, "a dataset text file");
}

Result<std::vector<TimeNs>> read_times_file(const std::filesystem::path& path) {
  auto text = read_index_text(path);
  if (!text) return text.error();
  const std::vector<io::TextLine> lines = io::data_lines(*text, io::Comments::kWholeLine);
  std::vector<TimeNs> times;
  times.reserve(lines.size());
  std::array<std::string_view, 1> fields;
  for (const io::TextLine& line : lines) {
    const std::string where = io::location(path.string(), line.number);
    if (io::split_fields(line.text, fields) != 1) return input_error(where + "expected one time in seconds per line");
    auto t_ns = parse_seconds_ns(fields[0]);
    if (!t_ns) return input_error(where + t_ns.error().message);
    if (!times.empty()) UNO_TRY(check_increasing(times.back(), *t_ns, path, line.number));
    times.push_back(*t_ns);
  }
  return times;
}

}  // namespace uno::dataset
