#include "backend/bundle_problem.hpp"

#include <array>
#include <cstdint>
#include <string>

#include "backend/inverse_depth_reprojection.hpp"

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
  BundleObservation& ob = observations_[static_cast<std::size_t>(num_observations_)];
  ob = BundleObservation{};
  ob.landmark = landmark;
  ob.keyframe = keyframe;
  ob.xy = xy;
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

Result<int> BundleProblem::add_photometric_point(const PhotometricPoint& point) {
  if (num_points_ >= kMaxPhotometricPoints)
    return runtime_error("bundle problem: photometric point capacity (" + std::to_string(kMaxPhotometricPoints) +
                         ") is full");
  if (point.host_keyframe < 0 || point.host_keyframe >= num_keyframes_)
    return usage_error("bundle problem: photometric point host keyframe " + std::to_string(point.host_keyframe) +
                       " does not exist");
  if (!(point.inv_depth_per_m >= 0.0) || !std::isfinite(point.inv_depth_per_m))
    return usage_error("bundle problem: photometric point inverse depth must be finite and >= 0");
  points_[static_cast<std::size_t>(num_points_)] = point;
  return num_points_++;
}

void BundleProblem::clear() {
  num_keyframes_ = num_landmarks_ = num_observations_ = num_edges_ = num_points_ = 0;
  images_.fill(KeyframeImage{});
  scale_gauge_ = ScaleGauge{};
  prior_.num_blocks = 0;
}

Vec3 BundleProblem::landmark_point_world(int l) const {
  const BundleLandmark& lm = landmark(l);
  const Vec3 p_host = Vec3(lm.xy_host.x(), lm.xy_host.y(), 1.0) / lm.inv_depth_per_m;
  return keyframe(lm.host_keyframe).T_cam_world.inverse() * p_host;
}

namespace {

constexpr int kDropped = -1;

std::size_t at(int i) { return static_cast<std::size_t>(i); }

}  // namespace

void BundleProblem::reanchor_first_keyframe_landmarks(ObservationFlags& remove_obs, LandmarkFlags& keep_landmark) {
  // First observation of each landmark outside keyframe 0: the new anchor
  // of the landmarks keyframe 0 hosts.
  std::array<int, kMaxWindowLandmarks> first_obs;
  first_obs.fill(kDropped);
  for (int o = 0; o < num_observations_; ++o) {
    const BundleObservation& ob = observations_[at(o)];
    if (ob.keyframe != 0 && first_obs[at(ob.landmark)] == kDropped) first_obs[at(ob.landmark)] = o;
  }
  for (int l = 0; l < num_landmarks_; ++l) {
    BundleLandmark& lm = landmarks_[at(l)];
    keep_landmark[at(l)] = 1;
    if (lm.host_keyframe != 0) continue;
    const int o = first_obs[at(l)];
    if (o == kDropped) {
      keep_landmark[at(l)] = 0;
      continue;
    }
    // Same point, new anchor: q = inv_depth * p_new_host (homogeneous, finite at infinity).
    const int new_host = observations_[at(o)].keyframe;
    const SE3 T_new_old = keyframes_[at(new_host)].T_cam_world * keyframes_[0].T_cam_world.inverse();
    const Vec3 q = inverse_depth_point_in_target(T_new_old, lm.xy_host, lm.inv_depth_per_m);
    if (!is_projectable(q)) {
      keep_landmark[at(l)] = 0;
      continue;
    }
    lm.host_keyframe = new_host;
    lm.xy_host = q.head<2>() / q.z();
    lm.inv_depth_per_m /= q.z();
    lm.prior_depth = std::numeric_limits<double>::quiet_NaN();
    lm.prior_weight = 0.0;
    remove_obs[at(o)] = 1;
  }
}

int BundleProblem::compact_landmarks(ObservationFlags& remove_obs, const LandmarkFlags& keep_landmark,
                                     LandmarkIndices& remap) {
  // Observations that stay: not in keyframe 0, not an anchor, of a kept landmark.
  std::array<int, kMaxWindowLandmarks> remaining{};
  for (int o = 0; o < num_observations_; ++o) {
    const BundleObservation& ob = observations_[at(o)];
    if (ob.keyframe == 0 || !keep_landmark[at(ob.landmark)]) remove_obs[at(o)] = 1;
    if (!remove_obs[at(o)]) ++remaining[at(ob.landmark)];
  }
  int n_landmarks = 0;
  for (int l = 0; l < num_landmarks_; ++l) {
    if (!keep_landmark[at(l)] || remaining[at(l)] == 0) {
      remap[at(l)] = kDropped;
      continue;
    }
    remap[at(l)] = n_landmarks;
    BundleLandmark lm = landmarks_[at(l)];
    lm.host_keyframe -= 1;
    landmarks_[at(n_landmarks++)] = lm;
  }
  return n_landmarks;
}

int BundleProblem::compact_observations(const ObservationFlags& remove_obs, const LandmarkIndices& remap) {
  int n_obs = 0;
  for (int o = 0; o < num_observations_; ++o) {
    if (remove_obs[at(o)] || remap[at(observations_[at(o)].landmark)] == kDropped) continue;
    BundleObservation ob = observations_[at(o)];
    ob.landmark = remap[at(ob.landmark)];
    ob.keyframe -= 1;
    observations_[at(n_obs++)] = ob;
  }
  return n_obs;
}

int BundleProblem::compact_edges() {
  int n_edges = 0;
  for (int e = 0; e < num_edges_; ++e) {
    RelativePoseEdge edge = edges_[at(e)];
    if (edge.keyframe_i == 0 || edge.keyframe_j == 0) continue;
    edge.keyframe_i -= 1;
    edge.keyframe_j -= 1;
    edges_[at(n_edges++)] = edge;
  }
  return n_edges;
}

void BundleProblem::drop_oldest_keyframe(std::span<int> landmark_remap) {
  if (num_keyframes_ == 0) return;
  prior_.num_blocks = 0;  // dropped with the rest of keyframe 0's information

  ObservationFlags remove_obs{};
  LandmarkFlags keep_landmark{};
  reanchor_first_keyframe_landmarks(remove_obs, keep_landmark);
  LandmarkIndices remap{};
  const int n_landmarks = compact_landmarks(remove_obs, keep_landmark, remap);
  for (int l = 0; l < num_landmarks_ && l < static_cast<int>(landmark_remap.size()); ++l)
    landmark_remap[at(l)] = remap[at(l)];
  const int n_obs = compact_observations(remove_obs, remap);
  const int n_edges = compact_edges();

  int n_points = 0;
  for (int p = 0; p < num_points_; ++p) {
    PhotometricPoint point = points_[at(p)];
    if (point.host_keyframe == 0) continue;
    point.host_keyframe -= 1;
    points_[at(n_points++)] = point;
  }
  num_points_ = n_points;
  for (int k = 1; k < num_keyframes_; ++k) {
    keyframes_[at(k - 1)] = keyframes_[at(k)];
    images_[at(k - 1)] = images_[at(k)];
  }
  images_[at(num_keyframes_ - 1)] = KeyframeImage{};
  num_keyframes_ -= 1;
  num_landmarks_ = n_landmarks;
  num_observations_ = n_obs;
  num_edges_ = n_edges;
  scale_gauge_ = ScaleGauge{};
}

}  // namespace uno
