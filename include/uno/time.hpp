// Timestamps: signed 64-bit nanoseconds everywhere inside uno.
//
// Files store seconds as decimal text; conversion happens only at the I/O
// boundary so that no float rounding enters the pipeline's clock.
#pragma once

#include <cstdint>

namespace uno {

using TimeNs = std::int64_t;

constexpr TimeNs kNsPerSecond = 1'000'000'000;

constexpr double ns_to_seconds(TimeNs t_ns) { return static_cast<double>(t_ns) * 1e-9; }

}  // namespace uno
