// The data of one sliding-window bundle adjustment, in fixed-capacity
// storage (window_capacity.hpp): keyframes, inverse-depth landmarks hosted
// by a keyframe, their observations in the other keyframes, and
// relative-pose edges. The BundleAdjuster refines the keyframe poses,
// affine depth parameters and inverse depths in place.
//
// Landmark l with host keyframe h lives at
//   p_world = T_world_host * (xy_host, 1) / inv_depth_per_m.
// Its optional depth prior is an affine-invariant depth d^ in the host (e.g.
// a monocular depth network's output); metric depth = A_h * d^ + B_h with
// the host's (affine_scale, affine_shift_m).
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>
#include <span>

#include "backend/keyframe_image.hpp"
#include "backend/marginal_prior.hpp"
#include "backend/se3_tangent.hpp"
#include "backend/window_capacity.hpp"
#include "uno/camera/camera.hpp"
#include "uno/result.hpp"
#include "uno/se3.hpp"

namespace uno {

struct BundleKeyframe {
  SE3 T_cam_world;
  bool pose_fixed = false;  // keyframe 0 is always held fixed (gauge), see bundle_adjuster.hpp
  // Depth-prior affine map of this keyframe (metric = A * prior + B). With
  // has_affine the adjuster estimates (A, B); without, they are constants.
  bool has_affine = false;
  double affine_scale = 1.0;    // A, metres per prior unit
  double affine_shift_m = 0.0;  // B
  // Affine brightness of the image (photometric_residual.hpp): estimated
  // when the keyframe takes part in the photometric term, except in the
  // first keyframe with an image, which holds the brightness gauge.
  double brightness_a = 0.0;
  double brightness_b = 0.0;
};

struct BundleLandmark {
  int host_keyframe = -1;
  Vec2 xy_host = Vec2::Zero();  // normalised bearing in the host, held fixed
  double inv_depth_per_m = 0.0;
  double prior_depth = std::numeric_limits<double>::quiet_NaN();  // affine-invariant units; NaN: none
  // Weight of the prior residual (inv_depth - 1 / (A d^ + B))^2 in the cost.
  // Reprojection residuals (normalised units) enter with unit weight, so
  // for a prior with inverse-depth sigma s (1/m) and image noise sigma_n
  // (normalised) the balanced weight is (sigma_n / s)^2.
  double prior_weight = 0.0;

  bool has_prior() const { return !std::isnan(prior_depth) && prior_weight > 0.0; }
};

struct BundleObservation {
  int landmark = -1;
  int keyframe = -1;  // never the landmark's host (the host bearing is the anchor)
  Vec2 xy = Vec2::Zero();  // normalised image point
  // Geometric term (geometric_residual.hpp): the depth prior sampled at xy
  // in this keyframe (affine-invariant units, NaN: none) and the weight of
  // the squared normalised depth difference against the host's sample
  // (0: no geometric residual). Needs a landmark prior and both keyframes
  // with an affine map.
  double prior_depth = std::numeric_limits<double>::quiet_NaN();
  double geometric_weight = 0.0;

  bool has_geometric() const { return !std::isnan(prior_depth) && geometric_weight > 0.0; }
};

// A pixel with gradient of a host keyframe's image, the unknown its inverse
// depth along the fixed bearing: the direct (photometric) term's point.
struct PhotometricPoint {
  int host_keyframe = -1;
  Vec2 uv_host_px = Vec2::Zero();  // level-0 pixel in the host image
  Vec2 xy_host = Vec2::Zero();     // its normalised bearing (the undistorted uv)
  double inv_depth_per_m = 0.0;
};

// Pose-graph edge: a measured T_j_i = T_cam_j_world * T_cam_i_world^-1 (maps
// points of camera i into camera j) with a 6x6 information matrix on the
// residual r = log(T_j * T_i^-1 * T_j_i_measured^-1), ordered (rho, phi);
// information is symmetric positive semi-definite (inverse covariance of r).
struct RelativePoseEdge {
  int keyframe_i = -1;
  int keyframe_j = -1;
  SE3 T_j_i;
  Mat6 information = Mat6::Identity();
};

// Monocular scale gauge: the distance between the centres of two keyframes
// is softly held at distance_m (see bundle_adjuster.hpp). keyframe_a = -1
// switches it off, for windows whose scale other terms fix (relative-pose
// edges with metric translation, or fixed poses).
struct ScaleGauge {
  int keyframe_a = 0;
  int keyframe_b = 1;
  double distance_m = 0.0;  // <= 0: taken from the poses when the solve starts
};

class BundleProblem {
 public:
  // Each returns the new element's index, or a kRuntime error when its
  // capacity is full or a kUsage error when an index or value is invalid.
  Result<int> add_keyframe(const BundleKeyframe& keyframe);
  Result<int> add_landmark(const BundleLandmark& landmark);
  Result<int> add_observation(int landmark, int keyframe, const Vec2& xy);
  Result<int> add_relative_pose_edge(const RelativePoseEdge& edge);
  // Photometric term: the camera that maps bearings to the images' pixels
  // (not owned; must outlive the solves), each keyframe's image (views not
  // owned, see keyframe_image.hpp) and the points. Without a camera or
  // points the term is absent. clear() removes images and points.
  void set_camera(const Camera* camera) { camera_ = camera; }
  const Camera* camera() const { return camera_; }
  void set_image(int keyframe, const KeyframeImage& image) { images_[static_cast<std::size_t>(keyframe)] = image; }
  const KeyframeImage& image(int keyframe) const { return images_[static_cast<std::size_t>(keyframe)]; }
  Result<int> add_photometric_point(const PhotometricPoint& point);
  int num_photometric_points() const { return num_points_; }
  PhotometricPoint& photometric_point(int p) { return points_[static_cast<std::size_t>(p)]; }
  const PhotometricPoint& photometric_point(int p) const { return points_[static_cast<std::size_t>(p)]; }
  void set_scale_gauge(const ScaleGauge& gauge) { scale_gauge_ = gauge; }
  // A marginalisation prior on some keyframes' poses (its keyframe indices
  // must be valid here); num_blocks == 0 removes it. clear() removes it too.
  MarginalPrior& marginal_prior() { return prior_; }
  const MarginalPrior& marginal_prior() const { return prior_; }
  void clear();

  int num_keyframes() const { return num_keyframes_; }
  int num_landmarks() const { return num_landmarks_; }
  int num_observations() const { return num_observations_; }
  int num_edges() const { return num_edges_; }

  BundleKeyframe& keyframe(int k) { return keyframes_[static_cast<std::size_t>(k)]; }
  const BundleKeyframe& keyframe(int k) const { return keyframes_[static_cast<std::size_t>(k)]; }
  BundleLandmark& landmark(int l) { return landmarks_[static_cast<std::size_t>(l)]; }
  const BundleLandmark& landmark(int l) const { return landmarks_[static_cast<std::size_t>(l)]; }
  BundleObservation& observation(int o) { return observations_[static_cast<std::size_t>(o)]; }
  const BundleObservation& observation(int o) const { return observations_[static_cast<std::size_t>(o)]; }
  const RelativePoseEdge& edge(int e) const { return edges_[static_cast<std::size_t>(e)]; }
  const ScaleGauge& scale_gauge() const { return scale_gauge_; }
  ScaleGauge& scale_gauge() { return scale_gauge_; }

  // p_world of landmark l from its host pose and inverse depth (inf when inv_depth == 0).
  Vec3 landmark_point_world(int l) const;

  // Sliding: removes keyframe 0 and renumbers the rest (k -> k - 1). The
  // photometric points it hosts go with it (their bearings are its pixels). Its
  // information is dropped, not marginalised: its observations and edges go,
  // and each landmark it hosted is re-anchored in the keyframe of its first
  // remaining observation (bearing and inverse depth from the current
  // estimate; that observation becomes the anchor; the depth prior, which
  // belonged to the old host's depth map, is dropped). Landmarks left with no
  // observation are removed. The scale gauge resets to keyframes 0 and 1 at
  // their current distance, so the window keeps its scale. landmark_remap (length >= num_landmarks() before
  // the call, may be empty) receives each old landmark's new index or -1.
  void drop_oldest_keyframe(std::span<int> landmark_remap);

 private:
  using ObservationFlags = std::array<std::uint8_t, kMaxWindowObservations>;
  using LandmarkFlags = std::array<std::uint8_t, kMaxWindowLandmarks>;
  using LandmarkIndices = std::array<int, kMaxWindowLandmarks>;
  // The steps of drop_oldest_keyframe, in order.
  void reanchor_first_keyframe_landmarks(ObservationFlags& remove_obs, LandmarkFlags& keep_landmark);
  int compact_landmarks(ObservationFlags& remove_obs, const LandmarkFlags& keep_landmark, LandmarkIndices& remap);
  int compact_observations(const ObservationFlags& remove_obs, const LandmarkIndices& remap);
  int compact_edges();

  std::array<BundleKeyframe, kMaxWindowKeyframes> keyframes_{};
  std::array<BundleLandmark, kMaxWindowLandmarks> landmarks_{};
  std::array<BundleObservation, kMaxWindowObservations> observations_{};
  std::array<RelativePoseEdge, kMaxRelativePoseEdges> edges_{};
  std::array<KeyframeImage, kMaxWindowKeyframes> images_{};
  std::array<PhotometricPoint, kMaxPhotometricPoints> points_{};
  const Camera* camera_ = nullptr;
  int num_points_ = 0;
  ScaleGauge scale_gauge_{};
  MarginalPrior prior_{};
  int num_keyframes_ = 0;
  int num_landmarks_ = 0;
  int num_observations_ = 0;
  int num_edges_ = 0;
};

}  // namespace uno
