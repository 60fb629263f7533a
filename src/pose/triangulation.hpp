// Triangulation of points from normalised image observations.
#pragma once

#include <span>

#include "uno/se3.hpp"

namespace uno {

struct Triangulated {
  Vec3 p_ref = Vec3::Zero();  // the point in the reference camera frame
  double depth_ref = 0.0;     // z in the reference camera (m)
  double depth_cur = 0.0;     // z in the current camera (m)
  double parallax_deg = 0.0;  // angle between the two viewing rays
  bool valid = false;         // finite, and in front of both cameras
};

// Midpoint two-view triangulation: the point halfway along the shortest
// segment between the two viewing rays. T_cur_ref maps reference-frame
// points into the current frame; xy_* are normalised image points. Exact on
// noise-free input; invalid for (near-)parallel rays or a point behind
// either camera. parallax_deg is filled in whenever it is finite.
Triangulated triangulate_two_view(const SE3& T_cur_ref, const Vec2& xy_ref, const Vec2& xy_cur);

// Multi-view triangulation in the world frame: linear least squares on the
// projection equations, then Gauss-Newton on the normalised reprojection
// error. False (p_world untouched) with fewer than two views, mismatched
// spans, a degenerate geometry (no baseline / parallel rays) or a result
// that is not in front of every camera.
bool triangulate_multi_view(std::span<const SE3> T_cam_world, std::span<const Vec2> xy, Vec3* p_world);

}  // namespace uno
