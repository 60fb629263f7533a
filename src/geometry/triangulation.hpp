// Two-view midpoint triangulation, used to count points in front of both
// cameras (cheirality) and to measure parallax.
#pragma once

#include <cmath>

#include "core/det_math.hpp"
#include "uno/se3.hpp"

namespace uno {

struct RayDepths {
  double depth_ref = 0;  // z of the point in the reference camera
  double depth_cur = 0;  // z of the point in the current camera
  bool parallel = true;  // rays (nearly) parallel: depths undefined, point at infinity
};

// Below this squared sine of the ray angle (~0.006 deg) the depths are noise.
constexpr double kMinTriangulationSin2 = 1e-8;

// Closest approach of the ray through x_ref (from the reference centre, at
// t_cur_ref in the current frame) and the ray through x_cur. x are
// homogeneous (x, y, 1), so the ray parameters are the depths.
inline RayDepths triangulate_depths(const Mat3& R_cur_ref, const Vec3& t_cur_ref, const Vec3& x_ref,
                                    const Vec3& x_cur) {
  const Vec3 a = R_cur_ref * x_ref;
  const Vec3& b = x_cur;
  const double aa = a.squaredNorm();
  const double bb = b.squaredNorm();
  const double ab = a.dot(b);
  const double det = aa * bb - ab * ab;
  RayDepths out;
  if (det <= kMinTriangulationSin2 * aa * bb) return out;
  const double at = a.dot(t_cur_ref);
  const double bt = b.dot(t_cur_ref);
  out.depth_ref = (ab * bt - bb * at) / det;
  out.depth_cur = (aa * bt - ab * at) / det;
  out.parallel = false;
  return out;
}

// Parallax of a correspondence under rotation R: the angle between the two
// viewing rays at the point, radians. Scale-free: it needs no translation.
inline double ray_angle_rad(const Mat3& R_cur_ref, const Vec3& x_ref, const Vec3& x_cur) {
  const Vec3 a = R_cur_ref * x_ref;
  return det_atan2(a.cross(x_cur).norm(), a.dot(x_cur));
}

}  // namespace uno
