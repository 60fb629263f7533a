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

// core/seconds_text's parser with an error that quotes the text (kInput);
// callers add file and line.
Result<TimeNs> parse_seconds_ns(std::string_view text);

// Integer nanoseconds, optionally signed.
Result<TimeNs> parse_integer_ns(std::string_view text);

// "-12.000000500": exact seconds text for messages (core/seconds_text's
// format, as a string).
std::string format_seconds(TimeNs t_ns);

}  // namespace uno::dataset
