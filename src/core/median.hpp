// Medians of scratch buffers the caller owns: no allocation, so they serve
// the per-frame paths. Both reorder the values (std::nth_element), and both
// are deterministic: the same values in the same order give the same bits.
#pragma once

#include <algorithm>
#include <cstddef>
#include <span>

namespace uno {

// The element at index size / 2 once sorted: the median for an odd count,
// the upper of the two middle values for an even one. Robust thresholds
// (parallax, residual scale, depth ratios) use it: it is one of the values
// themselves, found in one partial sort. values must not be empty.
inline double upper_median_in_place(std::span<double> values) {
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

// The statistical median: for an even count the mean of the two middle
// values (the MAD scale estimates want it). values must not be empty.
inline double median_in_place(std::span<double> values) {
  const double upper = upper_median_in_place(values);
  if (values.size() % 2 == 1) return upper;
  // After nth_element every value before the middle is <= it: the lower
  // middle value is their maximum.
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  return 0.5 * (upper + *std::max_element(values.begin(), middle));
}

}  // namespace uno
