// Two-view triangulation: the closest approach of two viewing rays, used to
// count points in front of both cameras (cheirality), by pose/triangulation
// for the midpoint point, and the parallax of a correspondence.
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

// The closest approach of the lines s u (through the origin) and c + r v:
// the 2x2 normal equations of min |s u - r v - c|^2, the one two-view
// triangulation of uno (the cheirality depths below and
// pose/triangulation's midpoint point both solve it). parallel when
// |u x v|^2 <= min_sin2 |u|^2 |v|^2; a NaN input is not "parallel", its NaN
// parameters fail every depth test after it.
struct RayApproach {
  double s = 0;          // parameter along u
  double r = 0;          // parameter along v
  bool parallel = true;  // s and r undefined (left 0)
};

inline RayApproach closest_approach(const Vec3& u, const Vec3& v, const Vec3& c, double min_sin2) {
  const double uu = u.squaredNorm();
  const double vv = v.squaredNorm();
  const double uv = u.dot(v);
  const double det = uu * vv - uv * uv;  // = |u x v|^2
  RayApproach out;
  if (det <= min_sin2 * uu * vv) return out;
  const double uc = u.dot(c);
  const double vc = v.dot(c);
  out.s = (vv * uc - uv * vc) / det;
  out.r = (uv * uc - uu * vc) / det;
  out.parallel = false;
  return out;
}

// Closest approach of the ray through x_ref (from the reference centre, at
// t_cur_ref in the current frame) and the ray through x_cur. x are
// homogeneous (x, y, 1), so the ray parameters are the depths.
inline RayDepths triangulate_depths(const Mat3& R_cur_ref, const Vec3& t_cur_ref, const Vec3& x_ref,
                                    const Vec3& x_cur) {
  // d_ref (R x_ref) + t = d_cur x_cur, i.e. c = -t (negation is exact: same bits as solving with +t).
  const RayApproach ray = closest_approach(R_cur_ref * x_ref, x_cur, -t_cur_ref, kMinTriangulationSin2);
  RayDepths out;
  if (ray.parallel) return out;
  out.depth_ref = ray.s;
  out.depth_cur = ray.r;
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
