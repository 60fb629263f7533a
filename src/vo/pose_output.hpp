// PoseOutput: where the odometry's estimates go (the caller's sink) and
// the statistics that count them. Made per call of process()/finish(), so
// the parts that emit (the state machine, the pending frames, the back-end
// collection) write through one place.
#pragma once

#include <cstdint>

#include "uno/odometry.hpp"
#include "uno/pose_sink.hpp"

namespace uno {

class PoseOutput {
 public:
  PoseOutput(PoseSink& sink, OdometryStats& stats) : sink_(sink), stats_(stats) {}

  Status emit(std::uint64_t index, TimeNs t_ns, TrackingState state, const SE3& T_world_cam, bool keyframe,
              double ground_height = kNoGroundHeight) {
    PoseEstimate estimate;
    estimate.index = index;
    estimate.t_ns = t_ns;
    estimate.state = state;
    estimate.T_world_cam = T_world_cam;
    estimate.keyframe = keyframe;
    estimate.ground_height = ground_height;
    if (estimate.has_pose()) {
      ++stats_.with_pose;
    } else {
      ++stats_.without_pose;
    }
    if (keyframe) ++stats_.keyframes;
    if (state == TrackingState::kPredicted) ++stats_.predicted;
    return sink_.write(estimate);
  }

 private:
  PoseSink& sink_;
  OdometryStats& stats_;
};

}  // namespace uno
