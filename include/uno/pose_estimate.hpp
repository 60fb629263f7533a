// PoseEstimate: what uno says about one frame.
#pragma once

#include <cstdint>

#include "uno/se3.hpp"
#include "uno/time.hpp"

namespace uno {

enum class TrackingState {
  kNoEstimate,    // no pose for this frame (before initialisation, or lost)
  kInitialising,  // pose filled in once the two-view initialisation succeeded
  kTracking,      // tracked against the local map
  kRecovered,     // first frame after a re-initialisation; continuity kept as far as possible
};

const char* to_string(TrackingState state);

struct PoseEstimate {
  std::uint64_t index = 0;
  TimeNs t_ns = 0;
  TrackingState state = TrackingState::kNoEstimate;
  SE3 T_world_cam;  // meaningful only when state != kNoEstimate
  bool keyframe = false;

  bool has_pose() const { return state != TrackingState::kNoEstimate; }
};

}  // namespace uno
