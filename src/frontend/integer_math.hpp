// Exact integer helpers for the fixed-point front-end.
#pragma once

#include <cmath>
#include <cstdint>

namespace uno {

// floor(sqrt(n)) for 0 <= n < 2^62, exact. The double square root is only a
// starting guess (n may not be representable, and sqrt may round up); the
// integer correction makes the result the mathematically defined floor, so
// it is the same on every architecture whatever the FPU does.
inline std::int64_t isqrt_floor(std::int64_t n) {
  if (n <= 0) return 0;
  auto r = static_cast<std::int64_t>(std::sqrt(static_cast<double>(n)));
  while (r * r > n) --r;
  while ((r + 1) * (r + 1) <= n) ++r;
  return r;
}

// Smaller eigenvalue of the symmetric PSD matrix [a b; b c], rounded up by
// at most 1 (floor of the square root): ((a + c) - sqrt((a - c)^2 + 4 b^2)) / 2.
// a, c >= 0 and |a|, |b|, |c| < 2^30 keep every intermediate inside int64.
inline std::int64_t min_eigenvalue_2x2(std::int64_t a, std::int64_t b, std::int64_t c) {
  const std::int64_t diff = a - c;
  const std::int64_t root = isqrt_floor(diff * diff + 4 * b * b);
  return (a + c - root) / 2;
}

}  // namespace uno
