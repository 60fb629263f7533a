// Seconds as decimal text <-> TimeNs, exactly, without a double in between:
// "1403715273.262142976" is 1403715273262142976 ns, not the nearest double.
// One parser for every text timestamp uno reads: dataset time files
// (EuRoC, TUM, KITTI's %e), trajectory files and CLI arguments.
#pragma once

#include <optional>
#include <string_view>

#include "uno/time.hpp"

namespace uno {

// "[+-]digits[.digits][(e|E)[+-]digits]", at least one digit in the
// mantissa. Digits below one nanosecond are rounded to the nearest
// nanosecond, halves away from zero. nullopt for malformed text or a value
// outside the int64 nanosecond range.
std::optional<TimeNs> parse_seconds_text(std::string_view text);

// Writes "[-]S.NNNNNNNNN" (always 9 decimals, the exact value) plus a NUL;
// returns the length without the NUL, or -1 when it does not fit.
int format_seconds_text(char* buf, int capacity, TimeNs t_ns);

// Longest text format_seconds_text can produce ("-9223372036.854775808").
inline constexpr int kMaxSecondsTextChars = 21;

}  // namespace uno
