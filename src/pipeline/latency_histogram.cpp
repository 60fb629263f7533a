#include "pipeline/latency_histogram.hpp"

#include <algorithm>
#include <bit>
#include <cmath>

namespace uno::pipeline {

std::size_t LatencyHistogram::bucket_of(std::uint64_t value_ns) {
  if (value_ns < kSubBuckets) return static_cast<std::size_t>(value_ns);
  const int exponent = std::min(static_cast<int>(std::bit_width(value_ns)) - 1, kMaxExponent);
  const std::uint64_t clamped = std::min(value_ns, (std::uint64_t{1} << (kMaxExponent + 1)) - 1);
  const std::uint64_t sub = (clamped >> (exponent - kSubBucketBits)) & (kSubBuckets - 1);
  return static_cast<std::size_t>(exponent - kSubBucketBits + 1) * kSubBuckets + static_cast<std::size_t>(sub);
}

std::uint64_t LatencyHistogram::bucket_lower_ns(std::size_t bucket) {
  if (bucket < kSubBuckets) return bucket;
  const int exponent = static_cast<int>(bucket / kSubBuckets) + kSubBucketBits - 1;
  const std::uint64_t sub = bucket % kSubBuckets;
  return (kSubBuckets + sub) << (exponent - kSubBucketBits);
}

std::uint64_t LatencyHistogram::bucket_width_ns(std::size_t bucket) {
  if (bucket < kSubBuckets) return 1;
  const int exponent = static_cast<int>(bucket / kSubBuckets) + kSubBucketBits - 1;
  return std::uint64_t{1} << (exponent - kSubBucketBits);
}

void LatencyHistogram::record(std::int64_t latency_ns) {
  // A clock that stepped backwards gives a negative span: count it as 0
  // rather than as a huge unsigned value.
  const std::int64_t value_ns = std::max<std::int64_t>(latency_ns, 0);
  ++buckets_[bucket_of(static_cast<std::uint64_t>(value_ns))];
  min_ns_ = count_ == 0 ? value_ns : std::min(min_ns_, value_ns);
  max_ns_ = std::max(max_ns_, value_ns);
  sum_ns_ += value_ns;
  ++count_;
}

std::int64_t LatencyHistogram::quantile_ns(double q) const {
  if (count_ == 0) return 0;
  const auto rank = static_cast<std::uint64_t>(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(count_)));
  const std::uint64_t target = std::max<std::uint64_t>(rank, 1);
  if (target >= count_) return max_ns_;  // the top rank is the maximum, known exactly
  std::uint64_t seen = 0;
  for (std::size_t b = 0; b < kBucketCount; ++b) {
    seen += buckets_[b];
    if (seen < target) continue;
    // The midpoint halves the bucket's error; the exact extremes bound it.
    const std::uint64_t mid = bucket_lower_ns(b) + bucket_width_ns(b) / 2;
    return std::clamp(static_cast<std::int64_t>(mid), min_ns_, max_ns_);
  }
  return max_ns_;
}

}  // namespace uno::pipeline
