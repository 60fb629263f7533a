// CameraHeightScale: `uno run --camera-height M`, poses in metres for a
// camera at a known height above the ground (a car's). Every keyframe that
// carries a ground height h (PoseEstimate::ground_height, map units) gives
// one measurement of the scale, M / h; the scale used is the median of the
// last kScaleWindow of them (one bad plane fit, a kerb or a car's roof,
// does not move it).
//
// A changing scale must not make the position jump, so positions are
// integrated: each pose's displacement since the last re-anchoring is
// scaled by the current scale, and a new scale re-anchors at the frame it
// arrives with (position continuous, velocity follows the new scale).
// Rotations are unchanged. Frames before the first measurement have no
// metric pose: they come out as kNoEstimate (a pose in unknown units must
// not reach a flight controller). A re-initialisation (kRecovered) starts
// a new map whose scale may differ: its measurements start afresh, while
// the last scale is used until the first one arrives.
#pragma once

#include <array>
#include <cstdint>

#include "uno/pose_estimate.hpp"

namespace uno::cli {

class CameraHeightScale {
 public:
  static constexpr int kScaleWindow = 9;

  explicit CameraHeightScale(double camera_height_m) : camera_height_m_(camera_height_m) {}

  PoseEstimate apply(const PoseEstimate& estimate);

  bool has_scale() const { return has_scale_; }
  double metres_per_unit() const { return scale_; }
  std::uint64_t measurements() const { return measurements_; }

 private:
  void measure(double ground_height, const Vec3& p_map);

  double camera_height_m_;
  std::array<double, kScaleWindow> recent_{};
  int recent_count_ = 0;
  int recent_next_ = 0;
  std::uint64_t measurements_ = 0;
  bool has_scale_ = false;
  double scale_ = 1.0;
  Vec3 anchor_map_ = Vec3::Zero();     // map position at the last re-anchoring
  Vec3 anchor_metric_ = Vec3::Zero();  // its metric position
};

}  // namespace uno::cli
