#include "core/seconds_text.hpp"

#include <cinttypes>
#include <cstdint>
#include <cstdio>
#include <limits>

namespace uno {
namespace {

constexpr int kNsDecimals = 9;
// Exponents beyond this overflow int64 nanoseconds anyway; capping keeps
// the exponent arithmetic itself from overflowing on absurd input.
constexpr std::int64_t kMaxExponentMagnitude = 400;
constexpr std::int64_t kMaxMagnitude = std::numeric_limits<std::int64_t>::max();

bool is_digit(char c) { return c >= '0' && c <= '9'; }

// Consumes a run of digits from text[pos]; returns it as a view.
std::string_view take_digits(std::string_view text, std::size_t& pos) {
  const std::size_t begin = pos;
  while (pos < text.size() && is_digit(text[pos])) ++pos;
  return text.substr(begin, pos - begin);
}

bool append_digit(std::int64_t& value, char digit) {
  const int d = digit - '0';
  if (value > (kMaxMagnitude - d) / 10) return false;
  value = value * 10 + d;
  return true;
}

// The mantissa's digits as one sequence (integer part then fraction).
char digit_at(std::string_view int_digits, std::string_view frac_digits, std::int64_t i) {
  const auto n_int = static_cast<std::int64_t>(int_digits.size());
  return i < n_int ? int_digits[static_cast<std::size_t>(i)] : frac_digits[static_cast<std::size_t>(i - n_int)];
}

}  // namespace

std::optional<TimeNs> parse_seconds_text(std::string_view text) {
  std::size_t pos = 0;
  bool negative = false;
  if (pos < text.size() && (text[pos] == '+' || text[pos] == '-')) negative = text[pos++] == '-';
  const std::string_view int_digits = take_digits(text, pos);
  std::string_view frac_digits;
  if (pos < text.size() && text[pos] == '.') {
    ++pos;
    frac_digits = take_digits(text, pos);
  }
  if (int_digits.empty() && frac_digits.empty()) return std::nullopt;

  std::int64_t exponent = 0;
  if (pos < text.size() && (text[pos] == 'e' || text[pos] == 'E')) {
    ++pos;
    bool exp_negative = false;
    if (pos < text.size() && (text[pos] == '+' || text[pos] == '-')) exp_negative = text[pos++] == '-';
    const std::string_view exp_digits = take_digits(text, pos);
    if (exp_digits.empty()) return std::nullopt;
    for (const char c : exp_digits) {
      exponent = exponent * 10 + (c - '0');
      if (exponent > kMaxExponentMagnitude) exponent = kMaxExponentMagnitude;
    }
    if (exp_negative) exponent = -exponent;
  }
  if (pos != text.size()) return std::nullopt;

  // value = mantissa_digits * 10^(exponent - n_frac); in ns shift by 9 more.
  const auto n_digits = static_cast<std::int64_t>(int_digits.size() + frac_digits.size());
  const std::int64_t shift = exponent - static_cast<std::int64_t>(frac_digits.size()) + kNsDecimals;
  const std::int64_t n_kept = shift >= 0 ? n_digits : n_digits + shift;

  std::int64_t magnitude = 0;
  for (std::int64_t i = 0; i < n_kept; ++i) {
    if (!append_digit(magnitude, digit_at(int_digits, frac_digits, i))) return std::nullopt;
  }
  if (shift < 0 && n_kept >= 0 && n_kept < n_digits && digit_at(int_digits, frac_digits, n_kept) >= '5') {
    if (magnitude == kMaxMagnitude) return std::nullopt;
    ++magnitude;
  }
  for (std::int64_t i = 0; i < shift && magnitude != 0; ++i) {
    if (!append_digit(magnitude, '0')) return std::nullopt;
  }
  return negative ? -magnitude : magnitude;
}

int format_seconds_text(char* buf, int capacity, TimeNs t_ns) {
  if (buf == nullptr || capacity <= 0) return -1;
  // Unsigned magnitude so that INT64_MIN has a representable absolute value.
  const bool negative = t_ns < 0;
  const std::uint64_t magnitude =
      negative ? ~static_cast<std::uint64_t>(t_ns) + 1U : static_cast<std::uint64_t>(t_ns);
  const auto ns_per_s = static_cast<std::uint64_t>(kNsPerSecond);
  const int n = std::snprintf(buf, static_cast<std::size_t>(capacity), "%s%" PRIu64 ".%09" PRIu64,
                              negative ? "-" : "", magnitude / ns_per_s, magnitude % ns_per_s);
  return (n < 0 || n >= capacity) ? -1 : n;
}

}  // namespace uno
