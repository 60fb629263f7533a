#include "dataset/decimal_time.hpp"

#include <charconv>
#include <utility>

#include "core/seconds_text.hpp"

namespace uno::dataset {
namespace {

Error not_a_time(std::string_view text, const char* expected) {
  // Appended piecewise: GCC 12's -Wrestrict misfires on "'" + std::string.
  std::string message = "'";
  message.append(text).append("' is not ").append(expected);
  return input_error(std::move(message));
}

}  // namespace

Result<TimeNs> parse_seconds_ns(std::string_view text) {
  const std::optional<TimeNs> t_ns = parse_seconds_text(text);
  if (!t_ns) return not_a_time(text, "a time in seconds (within +-292 years)");
  return *t_ns;
}

Result<TimeNs> parse_integer_ns(std::string_view text) {
  TimeNs t_ns = 0;
  const char* end = text.data() + text.size();
  const auto [stop, error] = std::from_chars(text.data(), end, t_ns);
  if (error == std::errc::result_out_of_range) return not_a_time(text, "a time within +-292 years");
  if (error != std::errc() || stop != end || text.empty()) return not_a_time(text, "an integer time in nanoseconds");
  return t_ns;
}

std::string format_seconds(TimeNs t_ns) {
  char buf[kMaxSecondsTextChars + 1];
  format_seconds_text(buf, sizeof buf, t_ns);
  return buf;
}

}  // namespace uno::dataset
