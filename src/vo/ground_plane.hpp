// GroundPlane: the camera's height above the ground under it, in the map's
// units, from the landmarks below the camera at a keyframe. For a camera on
// a car this is the classic monocular scale: the mounting height is known
// in metres (`uno run --camera-height M`), so metres per map unit = M / h.
//
// The fit: landmarks in the camera frame that lie below the optical centre
// and clearly below the horizon, in a forward wedge (the road ahead);
// RANSAC over planes through three of them whose normal is within
// kMaxTiltDeg of the camera's down axis (a car camera looks roughly level),
// inliers within kInlierRelative of the candidate's height (scale-free:
// the map's unit is arbitrary); the height of the best plane refined by
// least squares on its inliers. Too few candidates or inliers: no height
// (NaN). It reads the tracks and never changes them: the odometry's
// output is the same bits with or without it.
#pragma once

#include <cstdint>
#include <vector>

#include "uno/se3.hpp"
#include "vo/track_set.hpp"

namespace uno {

class GroundPlane {
 public:
  static constexpr int kMinPoints = 8;                 // candidates and inliers a height needs
  static constexpr int kIterations = 64;               // RANSAC planes tried
  static constexpr double kInlierRelative = 0.06;      // |n.p - h| / h for an inlier
  static constexpr double kMinBelowHorizon = 0.05;     // y / z of a candidate (about 3 degrees down)
  static constexpr double kMaxLateralPerHeight = 3.0;  // |x| / y: the road, not the kerb-side walls

  void configure(int max_points) { points_.reserve(static_cast<std::size_t>(max_points)); }
  // Height of the camera above the plane in map units; NaN when none is found.
  double camera_height(const TrackSet& tracks, const SE3& T_world_cam, std::uint64_t seed);

 private:
  std::vector<Vec3> points_;  // candidates in the camera frame (capacity set in configure)
};

}  // namespace uno
