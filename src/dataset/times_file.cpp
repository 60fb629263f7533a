#include "dataset/times_file.hpp"

#include "dataset/decimal_time.hpp"
#include "dataset/text_lines.hpp"

namespace uno::dataset {

Status check_increasing(TimeNs previous_t_ns, TimeNs t_ns, const std::filesystem::path& path, int line_number) {
  if (t_ns > previous_t_ns) return ok_status();
  return input_error(where(path, line_number) + ": time " + format_seconds(t_ns) +
                     " s does not come after the previous line's " + format_seconds(previous_t_ns) +
                     " s (times must strictly increase)");
}

Result<std::vector<TimeNs>> read_times_file(const std::filesystem::path& path) {
  auto lines = read_data_lines(path);
  if (!lines) return lines.error();
  std::vector<TimeNs> times;
  times.reserve(lines->size());
  for (const TextLine& line : *lines) {
    const auto fields = split_fields(line.text);
    if (fields.size() != 1) return input_error(where(path, line.number) + ": expected one time in seconds per line");
    auto t_ns = parse_seconds_ns(fields[0]);
    if (!t_ns) return input_error(where(path, line.number) + ": " + t_ns.error().message);
    if (!times.empty()) UNO_TRY(check_increasing(times.back(), *t_ns, path, line.number));
    times.push_back(*t_ns);
  }
  return times;
}

}  // namespace uno::dataset
