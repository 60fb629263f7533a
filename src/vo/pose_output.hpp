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

  // A real estimate, a motion-model pose (kPredicted) or none (kNoEstimate).
  Status emit(std::uint64_t index, TimeNs t_ns, TrackingState state, const SE3& T_world_cam, bool keyframe,
              double ground_height = kNoGroundHeight) {
    if (state == TrackingState::kPredicted) {
      ++stats_.predicted;
    } else if (state != TrackingState::kNoEstimate) {
      ++stats_.estimated;
    }
    return write(index, t_ns, state, T_world_cam, keyframe, ground_height);
  }
  // A pose given while an initialisation waits (OdometryStats::before_initialisation).
  Status emit_placeholder(std::uint64_t index, TimeNs t_ns, TrackingState state, const SE3& T_world_cam) {
    ++stats_.before_initialisation;
    return write(index, t_ns, state, T_world_cam, false, kNoGroundHeight);
  }
  // The map was built from the reference last emitted as a placeholder: its
  // pose anchors the map, so it is an estimate after all.
  void confirm_reference() {
    --stats_.before_initialisation;
    ++stats_.estimated;
  }

 private:
  Status write(std::uint64_t index, TimeNs t_ns, TrackingState state, const SE3& T_world_cam, bool keyframe,
               double ground_height) {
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
    return sink_.write(estimate);
  }

  PoseSink& sink_;
  OdometryStats& stats_;
};

}  // namespace uno
