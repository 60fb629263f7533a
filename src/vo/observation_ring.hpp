// ObservationRing: a fixed-capacity FIFO of frames, each with the tracks it
// saw (ascending track ids and their normalised positions) and a small
// per-frame record. It serves two places: the frames that wait for the
// two-view initialisation (PendingFrames) and the keyframes of the
// back-end's sliding window (KeyframeWindow). Optionally each observation
// also carries one float sample (the keyframes' depth-prior values, NaN =
// none). Storage is allocated once in configure(); push/pop never allocate.
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <span>
#include <vector>

#include "uno/se3.hpp"

namespace uno {

template <typename Record, int kCapacity>
class ObservationRing {
 public:
  static constexpr float kNoSample = std::numeric_limits<float>::quiet_NaN();
  static constexpr int capacity() { return kCapacity; }

  // with_samples: also store one float per observation (samples()).
  void configure(int max_tracks, bool with_samples = false) {
    max_tracks_ = max_tracks;
    ids_.resize(static_cast<std::size_t>(kCapacity) * max_tracks);
    xy_.resize(static_cast<std::size_t>(kCapacity) * max_tracks);
    samples_.assign(with_samples ? static_cast<std::size_t>(kCapacity) * max_tracks : 0, kNoSample);
    clear();
  }
  void clear() { first_ = size_ = 0; }
  int size() const { return size_; }
  bool empty() const { return size_ == 0; }
  bool full() const { return size_ == kCapacity; }

  // Appends a frame (the ring must not be full); ids must ascend (TrackSet
  // keeps them so), which lets readers merge them with other id lists.
  // samples (one per id, or empty = all NaN) are kept only when the ring
  // was configured with_samples.
  void push(const Record& record, std::span<const std::uint32_t> ids, std::span<const Vec2> xy_norm,
            std::span<const float> samples = {}) {
    const int s = (first_ + size_) % kCapacity;
    ++size_;
    records_[s] = record;
    const int n = std::min<int>(static_cast<int>(ids.size()), max_tracks_);
    counts_[s] = n;
    std::copy_n(ids.begin(), n, ids_.begin() + static_cast<std::ptrdiff_t>(offset(s)));
    std::copy_n(xy_norm.begin(), n, xy_.begin() + static_cast<std::ptrdiff_t>(offset(s)));
    if (samples_.empty()) return;
    const auto to = samples_.begin() + static_cast<std::ptrdiff_t>(offset(s));
    const int given = std::min<int>(static_cast<int>(samples.size()), n);
    std::copy_n(samples.begin(), given, to);
    std::fill(to + given, to + n, kNoSample);
  }
  void pop_front() {
    first_ = (first_ + 1) % kCapacity;
    --size_;
  }

  // k = 0 is the oldest frame.
  const Record& record(int k) const { return records_[slot(k)]; }
  Record& record(int k) { return records_[slot(k)]; }
  std::span<const std::uint32_t> ids(int k) const { return {ids_.data() + offset(slot(k)), count(k)}; }
  std::span<const Vec2> xy_norm(int k) const { return {xy_.data() + offset(slot(k)), count(k)}; }
  // Empty unless configured with_samples.
  std::span<const float> samples(int k) const {
    if (samples_.empty()) return {};
    return {samples_.data() + offset(slot(k)), count(k)};
  }

 private:
  int slot(int k) const { return (first_ + k) % kCapacity; }
  std::size_t offset(int s) const { return static_cast<std::size_t>(s) * max_tracks_; }
  std::size_t count(int k) const { return static_cast<std::size_t>(counts_[slot(k)]); }

  int max_tracks_ = 0;
  int first_ = 0;
  int size_ = 0;
  Record records_[kCapacity];
  int counts_[kCapacity] = {};
  std::vector<std::uint32_t> ids_;
  std::vector<Vec2> xy_;
  std::vector<float> samples_;
};

}  // namespace uno
