// PoseEstimate: what uno says about one frame.
#pragma once

#include <cstdint>
#include <limits>

#include "uno/se3.hpp"
#include "uno/time.hpp"

namespace uno {

enum class TrackingState {
  kNoEstimate,    // no pose for this frame (before initialisation, or lost)
  kInitialising,  // pose filled in once the two-view initialisation succeeded
  kTracking,      // tracked against the local map
  kRecovered,     // first frame after a re-initialisation; continuity kept as far as possible
  kPredicted,     // not tracked (unusable image, or lost for a moment): the motion model's pose
};

const char* to_string(TrackingState state);

// PoseEstimate::ground_height when the frame has none.
inline constexpr double kNoGroundHeight = std::numeric_limits<double>::quiet_NaN();

struct PoseEstimate {
  std::uint64_t index = 0;
  TimeNs t_ns = 0;
  TrackingState state = TrackingState::kNoEstimate;
  SE3 T_world_cam;  // meaningful only when state != kNoEstimate
  bool keyframe = false;
  // Keyframes: the camera's height above the ground plane fitted to the
  // landmarks below it, in the map's units (a car camera's known mounting
  // height in metres turns it into the map's scale: `uno run
  // --camera-height`). kNoGroundHeight (NaN) on other frames and where no
  // plane was found.
  double ground_height = kNoGroundHeight;

  bool has_pose() const { return state != TrackingState::kNoEstimate; }
};

}  // namespace uno
