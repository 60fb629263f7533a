#include "dataset/decimal_time.hpp"

#include <charconv>
#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <limits>
#include <utility>

namespace uno::dataset {
namespace {

constexpr int kNsDigits = 9;  // 1 s = 10^9 ns
// Exponents beyond this cannot give a representable non-zero time (int64 ns
// spans 19 digits); bounding them keeps the digit arithmetic in int range.
constexpr int kMaxExponentMagnitude = 400;
constexpr int kMaxExponentDigits = 3;

// The parts of "[+-]ddd[.ddd][e[+-]ddd]", as views into the text.
struct DecimalParts {
  bool negative = false;
  std::string_view integer_digits;
  std::string_view fraction_digits;
  int exponent = 0;
};

bool is_digit(char c) { return c >= '0' && c <= '9'; }

std::string_view take_digits(std::string_view text, std::size_t* pos) {
  const std::size_t begin = *pos;
  while (*pos < text.size() && is_digit(text[*pos])) ++*pos;
  return text.substr(begin, *pos - begin);
}

bool split_decimal(std::string_view text, DecimalParts* parts) {
  std::size_t pos = 0;
  if (pos < text.size() && (text[pos] == '+' || text[pos] == '-')) parts->negative = text[pos++] == '-';
  parts->integer_digits = take_digits(text, &pos);
  if (pos < text.size() && text[pos] == '.') {
    ++pos;
    parts->fraction_digits = take_digits(text, &pos);
  }
  if (parts->integer_digits.empty() && parts->fraction_digits.empty()) return false;
  if (pos < text.size() && (text[pos] == 'e' || text[pos] == 'E')) {
    ++pos;
    bool negative_exponent = false;
    if (pos < text.size() && (text[pos] == '+' || text[pos] == '-')) negative_exponent = text[pos++] == '-';
    const std::string_view exponent_digits = take_digits(text, &pos);
    if (exponent_digits.empty() || exponent_digits.size() > kMaxExponentDigits) return false;
    int exponent = 0;
    for (const char c : exponent_digits) exponent = exponent * 10 + (c - '0');
    if (exponent > kMaxExponentMagnitude) return false;
    parts->exponent = negative_exponent ? -exponent : exponent;
  }
  return pos == text.size();
}

// Appends one decimal digit to a non-negative accumulator; false on overflow.
bool push_digit(std::int64_t* value, int digit) {
  return !__builtin_mul_overflow(*value, 10, value) && !__builtin_add_overflow(*value, digit, value);
}

// The nanosecond magnitude of a split decimal: its digit string D times
// 10^scale, scale = exponent - fraction length + 9. Digits with a negative
// weight are dropped, the first of them rounding.
bool magnitude_ns(const DecimalParts& parts, std::int64_t* magnitude) {
  const int digit_count = static_cast<int>(parts.integer_digits.size() + parts.fraction_digits.size());
  const int scale = parts.exponent - static_cast<int>(parts.fraction_digits.size()) + kNsDigits;
  const int kept = digit_count + scale;  // digits of weight >= 1 ns
  auto digit_at = [&](int i) {
    const std::size_t n = parts.integer_digits.size();
    const char c = static_cast<std::size_t>(i) < n ? parts.integer_digits[i] : parts.fraction_digits[i - n];
    return c - '0';
  };
  std::int64_t value = 0;
  for (int i = 0; i < digit_count && i < kept; ++i) {
    if (!push_digit(&value, digit_at(i))) return false;
  }
  if (kept >= 0 && kept < digit_count && digit_at(kept) >= 5) {
    if (__builtin_add_overflow(value, 1, &value)) return false;
  }
  for (int i = digit_count; i < kept && value != 0; ++i) {
    if (!push_digit(&value, 0)) return false;
  }
  *magnitude = value;
  return true;
}

Error not_a_time(std::string_view text, const char* expected) {
  // Appended piecewise: GCC 12's -Wrestrict misfires on "'" + std::string.
  std::string message = "'";
  message.append(text).append("' is not ").append(expected);
  return input_error(std::move(message));
}

}  // namespace

Result<TimeNs> parse_seconds_ns(std::string_view text) {
  DecimalParts parts;
  if (!split_decimal(text, &parts)) return not_a_time(text, "a time in seconds");
  std::int64_t magnitude = 0;
  if (!magnitude_ns(parts, &magnitude)) return not_a_time(text, "a time within +-292 years");
  return parts.negative ? -magnitude : magnitude;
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
  // Work on the unsigned magnitude so that INT64_MIN formats too.
  const bool negative = t_ns < 0;
  const std::uint64_t magnitude =
      negative ? std::uint64_t{0} - static_cast<std::uint64_t>(t_ns) : static_cast<std::uint64_t>(t_ns);
  constexpr auto kNsPerSecondU = static_cast<std::uint64_t>(kNsPerSecond);
  char buf[32];
  std::snprintf(buf, sizeof buf, "%s%" PRIu64 ".%09" PRIu64, negative ? "-" : "", magnitude / kNsPerSecondU,
                magnitude % kNsPerSecondU);
  return buf;
}

}  // namespace uno::dataset
