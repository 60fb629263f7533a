#include "cli/camera_height_scale.hpp"

#include <cmath>
#include <span>

#include "core/median.hpp"

namespace uno::cli {

PoseEstimate CameraHeightScale::apply(const PoseEstimate& estimate) {
  if (!estimate.has_pose()) return estimate;
  if (estimate.state == TrackingState::kRecovered) recent_count_ = recent_next_ = 0;
  const Vec3& p_map = estimate.T_world_cam.translation();
  if (std::isfinite(estimate.ground_height) && estimate.ground_height > 0.0) measure(estimate.ground_height, p_map);
  PoseEstimate metric = estimate;
  if (!has_scale_) {
    metric.state = TrackingState::kNoEstimate;
    return metric;
  }
  metric.T_world_cam.translation() = anchor_metric_ + scale_ * (p_map - anchor_map_);
  metric.ground_height = estimate.ground_height * scale_;
  return metric;
}

void CameraHeightScale::measure(double ground_height, const Vec3& p_map) {
  recent_[static_cast<std::size_t>(recent_next_)] = camera_height_m_ / ground_height;
  recent_next_ = (recent_next_ + 1) % kScaleWindow;
  if (recent_count_ < kScaleWindow) ++recent_count_;
  ++measurements_;
  std::array<double, kScaleWindow> scratch = recent_;
  const double scale = median_in_place(std::span<double>(scratch.data(), static_cast<std::size_t>(recent_count_)));
  // The first scale anchors at the map's origin (the first camera), later
  // ones where the previous scale left the position.
  anchor_metric_ = has_scale_ ? Vec3(anchor_metric_ + scale_ * (p_map - anchor_map_)) : Vec3(scale * p_map);
  anchor_map_ = p_map;
  scale_ = scale;
  has_scale_ = true;
}

}  // namespace uno::cli
