// Little-endian serialisation of fixed-width fields, byte by byte.
//
// Used by file formats that must read the same on every architecture (the
// replay log): shifts and masks give the same bytes whatever the host's
// byte order, and never depend on struct layout or padding, so no struct is
// ever memcpy'd to or from a file. Doubles travel as their IEEE-754
// binary64 bit pattern, which preserves every value (NaN payloads, -0.0)
// bit for bit.
#pragma once

#include <bit>
#include <cstdint>
#include <limits>

namespace uno::io {

static_assert(std::numeric_limits<double>::is_iec559, "the replay log stores IEEE-754 binary64 doubles");

inline void store_u32_le(std::uint8_t* p, std::uint32_t v) {
  for (int i = 0; i < 4; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

inline void store_u64_le(std::uint8_t* p, std::uint64_t v) {
  for (int i = 0; i < 8; ++i) p[i] = static_cast<std::uint8_t>(v >> (8 * i));
}

// Two's complement, as C++20 guarantees for the conversion to unsigned.
inline void store_i64_le(std::uint8_t* p, std::int64_t v) { store_u64_le(p, static_cast<std::uint64_t>(v)); }

inline void store_f64_le(std::uint8_t* p, double v) { store_u64_le(p, std::bit_cast<std::uint64_t>(v)); }

inline std::uint32_t load_u32_le(const std::uint8_t* p) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(p[i]) << (8 * i);
  return v;
}

inline std::uint64_t load_u64_le(const std::uint8_t* p) {
  std::uint64_t v = 0;
  for (int i = 0; i < 8; ++i) v |= static_cast<std::uint64_t>(p[i]) << (8 * i);
  return v;
}

inline std::int64_t load_i64_le(const std::uint8_t* p) { return static_cast<std::int64_t>(load_u64_le(p)); }

inline double load_f64_le(const std::uint8_t* p) { return std::bit_cast<double>(load_u64_le(p)); }

}  // namespace uno::io
