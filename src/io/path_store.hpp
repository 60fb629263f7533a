// The path so far for /uno/path: a fixed array of poses. A long run does
// not grow it: when full, every other pose is dropped and from then on only
// every stride-th pose is kept (the stride doubles each time), so the path
// keeps its whole extent at a coarser step. The live view's sender thread
// and the MCAP file's writer each own one.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <span>

#include "io/foxglove_json.hpp"

namespace uno::io {

inline constexpr std::size_t kMaxPathPoses = 1024;
// The text of a full path (poses of ~140 characters, at most ~190).
inline constexpr std::size_t kPathTextBytes = kMaxPathPoses * 200 + 128;
// /uno/path is sent at most this often (and at the end of the run).
inline constexpr std::chrono::milliseconds kPathPeriod{1000};

class PathStore {
 public:
  void push(const TimedPose& pose) {
    if (seen_++ % stride_ != 0) return;
    if (count_ == kMaxPathPoses) {
      for (std::size_t i = 0; i < kMaxPathPoses / 2; ++i) poses_[i] = poses_[2 * i];
      count_ = kMaxPathPoses / 2;
      stride_ *= 2;
    }
    poses_[count_++] = pose;
  }
  std::span<const TimedPose> poses() const { return {poses_.data(), count_}; }
  // Changes whenever push() keeps a pose: tells the sender a new path is worth sending.
  std::size_t version() const { return seen_; }

 private:
  std::array<TimedPose, kMaxPathPoses> poses_{};
  std::size_t count_ = 0;
  std::size_t stride_ = 1;
  std::size_t seen_ = 0;
};

}  // namespace uno::io
