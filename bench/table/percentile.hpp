// Order statistics of per-frame timings.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

namespace uno::bench {

// Nearest-rank percentile (q in [0, 1]) of a copy of the samples; 0 when empty.
inline double percentile(std::vector<double> samples, double q) {
  if (samples.empty()) return 0.0;
  const double rank = std::ceil(q * static_cast<double>(samples.size()));
  const std::size_t index = rank < 1.0 ? 0 : std::min(samples.size() - 1, static_cast<std::size_t>(rank) - 1);
  std::nth_element(samples.begin(), samples.begin() + static_cast<std::ptrdiff_t>(index), samples.end());
  return samples[index];
}

}  // namespace uno::bench
