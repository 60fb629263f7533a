#include "backend/bundle_problem.hpp"

#include <string>

namespace uno {

Result<int> BundleProblem::add_keyframe(const BundleKeyframe& keyframe) {
  if (num_keyframes_ >= kMaxWindowKeyframes)
    return runtime_error("bundle problem: keyframe capacity (" + std::to_string(kMaxWindowKeyframes) + ") is full");
  keyframes_[static_cast<std::size_t>(num_keyframes_)] = keyframe;
  return num_keyframes_++;
}

Result<int> BundleProblem::add_landmark(const BundleLandmark& landmark) {
  if (num_landmarks_ >= kMaxWindowLandmarks)
    return runtime_error("bundle problem: landmark capacity (" + std::to_string(kMaxWindowLandmarks) + ") is full");
  if (landmark.host_keyframe < 0 || landmark.host_keyframe >= num_keyframes_)
    return usage_error("bundle problem: landmark host keyframe " + std::to_string(landmark.host_keyframe) +
                       " does not exist");
  if (!(landmark.inv_depth_per_m >= 0.0) || !std::isfinite(landmark.inv_depth_per_m))
    return usage_error("bundle problem: landmark inverse depth must be finite and >= 0");
  landmarks_[static_cast<std::size_t>(num_landmarks_)] = landmark;
  return num_landmarks_++;
}

Result<int> BundleProblem::add_observation(int landmark, int keyframe, const Vec2& xy) {
  if (num_observations_ >= kMaxWindowObservations)
    return runtime_error("bundle problem: observation capacity (" + std::to_string(kMaxWindowObservations) +
                         ") is full");
  if (landmark < 0 || landmark >= num_landmarks_)
    return usage_error("bundle problem: observation of unknown landmark " + std::to_string(landmark));
  if (keyframe < 0 || keyframe >= num_keyframes_)
    return usage_error("bundle problem: observation in unknown keyframe " + std::to_string(keyframe));
  if (keyframe == landmarks_[static_cast<std::size_t>(landmark)].host_keyframe)
    return usage_error("bundle problem: landmark " + std::to_string(landmark) +
                       " observed in its own host (the host bearing is the anchor, not a residual)");
  observations_[static_cast<std::size_t>(num_observations_)] = {landmark, keyframe, xy};
  return num_observations_++;
}

Result<int> BundleProblem::add_relative_pose_edge(const RelativePoseEdge& edge) {
  if (num_edges_ >= kMaxRelativePoseEdges)
    return runtime_error("bundle problem: relative-pose edge capacity (" + std::to_string(kMaxRelativePoseEdges) +
                         ") is full");
  if (edge.keyframe_i < 0 || edge.keyframe_i >= num_keyframes_ || edge.keyframe_j < 0 ||
      edge.keyframe_j >= num_keyframes_ || edge.keyframe_i == edge.keyframe_j)
    return usage_error("bundle problem: relative-pose edge needs two distinct existing keyframes");
  edges_[static_cast<std::size_t>(num_edges_)] = edge;
  return num_edges_++;
}

void BundleProblem::clear() {
  num_keyframes_ = num_landmarks_ = num_observations_ = num_edges_ = 0;
  scale_gauge_ = ScaleGauge{};
}

Vec3 BundleProblem::landmark_point_world(int l) const {
  const BundleLandmark& lm = landmark(l);
  const Vec3 p_host = Vec3(lm.xy_host.x(), lm.xy_host.y(), 1.0) / lm.inv_depth_per_m;
  return keyframe(lm.host_keyframe).T_cam_world.inverse() * p_host;
}

}  // namespace uno
