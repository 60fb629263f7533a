// Timestamps as they appear in dataset text files, converted to TimeNs
// without passing through a double: "1403715273.262142976" (EuRoC in
// seconds), "1305031102.175304" (TUM), "1.036986e-01" (KITTI's %e) and
// "1403715273262142976" (EuRoC's integer nanoseconds).
#pragma once

#include <string>
#include <string_view>

#include "uno/result.hpp"
#include "uno/time.hpp"

namespace uno::dataset {

// Decimal seconds with an optional sign, fraction and exponent. Digits
// below one nanosecond are rounded to the nearest nanosecond, halves away
// from zero. Errors (kInput) quote the text; callers add file and line.
Result<TimeNs> parse_seconds_ns(std::string_view text);

// Integer nanoseconds, optionally signed.
Result<TimeNs> parse_integer_ns(std::string_view text);

// "-12.000000500": exact seconds text for messages (the inverse of
// parse_seconds_ns).
std::string format_seconds(TimeNs t_ns);

}  // namespace uno::dataset
