// LatencyHistogram: p50 / p99 / max of a stage's per-frame latency in
// fixed storage (no heap, whatever the run's length: a live run has no
// frame count to size a sample buffer by).
//
// Log-linear buckets, as in HdrHistogram: values below 16 ns have a bucket
// each, above that every power of two is split into 16 buckets, so a
// quantile is reported within 1/32 of its value (bucket midpoint). The
// maximum, minimum and sum are exact. One writer (the stage's thread); read
// after the stages are joined.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>

namespace uno::pipeline {

class LatencyHistogram {
 public:
  static constexpr int kSubBucketBits = 4;
  static constexpr std::uint64_t kSubBuckets = std::uint64_t{1} << kSubBucketBits;
  // Values of 2^kMaxExponent ns (~39 hours) and more share the last octave.
  static constexpr int kMaxExponent = 47;
  static constexpr std::size_t kBucketCount = (kMaxExponent - kSubBucketBits + 2) * kSubBuckets;

  void record(std::int64_t latency_ns);

  std::uint64_t count() const { return count_; }
  std::int64_t max_ns() const { return max_ns_; }
  std::int64_t min_ns() const { return count_ > 0 ? min_ns_ : 0; }
  double mean_ns() const { return count_ > 0 ? static_cast<double>(sum_ns_) / static_cast<double>(count_) : 0.0; }
  // The q-quantile (0 < q <= 1), nearest-rank, within 1/32; 0 when empty.
  std::int64_t quantile_ns(double q) const;

 private:
  static std::size_t bucket_of(std::uint64_t value_ns);
  static std::uint64_t bucket_lower_ns(std::size_t bucket);
  static std::uint64_t bucket_width_ns(std::size_t bucket);

  std::array<std::uint64_t, kBucketCount> buckets_{};
  std::uint64_t count_ = 0;
  std::int64_t sum_ns_ = 0;
  std::int64_t min_ns_ = 0;
  std::int64_t max_ns_ = 0;
};

}  // namespace uno::pipeline
