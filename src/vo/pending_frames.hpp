// PendingFrames: frames seen while the two-view initialisation waits for
// parallax. Their poses cannot be known until the first map exists; once it
// does, each is posed by PnP against it from the track positions stored
// here. Capacity-bounded: when full, the oldest frame leaves with the
// rotation-only estimate it has (a static or rotating camera never gives
// parallax, and then "no translation" is the right answer).
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>
#include <vector>

#include "uno/se3.hpp"
#include "uno/time.hpp"

namespace uno {

constexpr int kMaxPendingFrames = 48;

struct PendingFrame {
  std::uint64_t index = 0;
  TimeNs t_ns = 0;
  Mat3 R_ref_cam = Mat3::Identity();  // rotation-only estimate relative to the reference frame
  int count = 0;                      // stored tracks
};

class PendingFrames {
 public:
  void configure(int max_tracks) {
    max_tracks_ = max_tracks;
    ids_.resize(static_cast<std::size_t>(kMaxPendingFrames) * max_tracks);
    xy_.resize(static_cast<std::size_t>(kMaxPendingFrames) * max_tracks);
    clear();
  }
  void clear() { first_ = size_ = 0; }
  int size() const { return size_; }
  bool full() const { return size_ == kMaxPendingFrames; }

  // Stores a frame; ids must be ascending (TrackSet keeps them so).
  void push(const PendingFrame& frame, std::span<const std::uint32_t> ids, std::span<const Vec2> xy_norm) {
    const int slot = (first_ + size_) % kMaxPendingFrames;
    ++size_;
    frames_[slot] = frame;
    const int n = std::min<int>(static_cast<int>(ids.size()), max_tracks_);
    frames_[slot].count = n;
    for (int i = 0; i < n; ++i) {
      ids_[offset(slot) + i] = ids[i];
      xy_[offset(slot) + i] = xy_norm[i];
    }
  }
  void pop_front() {
    first_ = (first_ + 1) % kMaxPendingFrames;
    --size_;
  }

  const PendingFrame& frame(int k) const { return frames_[slot(k)]; }
  std::span<const std::uint32_t> ids(int k) const { return {ids_.data() + offset(slot(k)), count(k)}; }
  std::span<const Vec2> xy_norm(int k) const { return {xy_.data() + offset(slot(k)), count(k)}; }

 private:
  int slot(int k) const { return (first_ + k) % kMaxPendingFrames; }
  std::size_t offset(int slot) const { return static_cast<std::size_t>(slot) * max_tracks_; }
  std::size_t count(int k) const { return static_cast<std::size_t>(frames_[slot(k)].count); }

  int max_tracks_ = 0;
  int first_ = 0;
  int size_ = 0;
  PendingFrame frames_[kMaxPendingFrames];
  std::vector<std::uint32_t> ids_;
  std::vector<Vec2> xy_;
};

}  // namespace uno
