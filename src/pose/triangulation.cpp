#include "pose/triangulation.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include <Eigen/Cholesky>
#include <Eigen/Eigenvalues>

#include "core/det_math.hpp"
#include "geometry/triangulation.hpp"
#include "pose/reprojection_jacobian.hpp"

namespace uno {
namespace {

// Rays whose cross-product (squared, relative) is below this are parallel:
// the depth along them is not observable.
constexpr double kMinRaySine2 = 1e-18;
// Reciprocal condition below which the linear system has no unique point.
constexpr double kMinNormalMatrixConditioning = 1e-12;
constexpr int kMultiViewGaussNewtonIterations = 10;
// Steps shorter than this (relative to the distance of the point) mean convergence.
constexpr double kRelativeStepTolerance = 1e-12;

double rad_to_deg(double rad) { return rad * 180.0 / std::numbers::pi; }

// atan2 of |a x b| and a . b stays accurate for nearly parallel rays, where acos loses half the digits.
double ray_angle_deg(const Vec3& a, const Vec3& b) { return rad_to_deg(det_atan2(a.cross(b).norm(), a.dot(b))); }

// Sum of squared reprojection errors; +inf if the point is behind a camera.
double reprojection_cost(std::span<const SE3> T_cam_world, std::span<const Vec2> xy, const Vec3& p_world) {
  double cost = 0.0;
  for (std::size_t i = 0; i < T_cam_world.size(); ++i) {
    const Vec3 p_cam = T_cam_world[i] * p_world;
    if (!is_projectable(p_cam)) return std::numeric_limits<double>::infinity();
    cost += (project_normalized(p_cam) - xy[i]).squaredNorm();
  }
  return cost;
}

// Each view contributes (x r3 - r1) . p = t1 - x t3 and (y r3 - r2) . p = t2 - y t3.
bool linear_multi_view(std::span<const SE3> T_cam_world, std::span<const Vec2> xy, Vec3* p_world) {
  Mat3 AtA = Mat3::Zero();
  Vec3 Atb = Vec3::Zero();
  for (std::size_t i = 0; i < T_cam_world.size(); ++i) {
    const Mat3& R = T_cam_world[i].rotation();
    const Vec3& t = T_cam_world[i].translation();
    for (int row = 0; row < 2; ++row) {
      const Vec3 a = xy[i](row) * R.row(2).transpose() - R.row(row).transpose();
      const double b = t(row) - xy[i](row) * t(2);
      AtA += a * a.transpose();
      Atb += a * b;
    }
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(AtA, Eigen::EigenvaluesOnly);
  const Vec3& lambda = eig.eigenvalues();
  if (!(lambda(0) > kMinNormalMatrixConditioning * lambda(2))) return false;
  *p_world = AtA.ldlt().solve(Atb);
  return p_world->allFinite();
}

}  // namespace

Triangulated triangulate_two_view(const SE3& T_cur_ref, const Vec2& xy_ref, const Vec2& xy_cur) {
  Triangulated out;
  const Mat3& R = T_cur_ref.rotation();
  const Vec3& t = T_cur_ref.translation();
  // Rays in the reference frame: p = d_ref f_ref and p = c_cur + d_cur g_cur,
  // with f = (x, y, 1) so that the ray parameters are depths along z.
  const Vec3 f_ref(xy_ref.x(), xy_ref.y(), 1.0);
  const Vec3 g_cur = R.transpose() * Vec3(xy_cur.x(), xy_cur.y(), 1.0);
  const Vec3 c_cur = -(R.transpose() * t);
  out.parallax_deg = ray_angle_deg(f_ref, g_cur);

  // Closest points: minimise |d_ref f_ref - d_cur g_cur - c_cur|^2.
  const RayApproach ray = closest_approach(f_ref, g_cur, c_cur, kMinRaySine2);
  const double d_ref = ray.s;
  const double d_cur = ray.r;
  if (ray.parallel || !(d_ref > 0.0) || !(d_cur > 0.0)) return out;  // parallel, or a ray would run backwards

  out.p_ref = 0.5 * (d_ref * f_ref + (c_cur + d_cur * g_cur));
  out.depth_ref = out.p_ref.z();
  out.depth_cur = (T_cur_ref * out.p_ref).z();
  out.valid = out.p_ref.allFinite() && std::isfinite(out.parallax_deg) && out.depth_ref > kMinProjectionDepth_m &&
              out.depth_cur > kMinProjectionDepth_m;
  return out;
}

bool triangulate_multi_view(std::span<const SE3> T_cam_world, std::span<const Vec2> xy, Vec3* p_world) {
  if (T_cam_world.size() < 2 || T_cam_world.size() != xy.size()) return false;
  Vec3 p;
  if (!linear_multi_view(T_cam_world, xy, &p)) return false;
  double cost = reprojection_cost(T_cam_world, xy, p);
  if (!std::isfinite(cost)) return false;

  // Own Gauss-Newton loop, not minimize_lm: it also stops on an LDLT failure and on a small relative step.
  for (int it = 0; it < kMultiViewGaussNewtonIterations; ++it) {
    Mat3 H = Mat3::Zero();
    Vec3 g = Vec3::Zero();
    for (std::size_t i = 0; i < T_cam_world.size(); ++i) {
      const Vec3 p_cam = T_cam_world[i] * p;
      const Mat23 J = reprojection_jacobian_point(T_cam_world[i].rotation(), p_cam);
      const Vec2 r = project_normalized(p_cam) - xy[i];
      H += J.transpose() * J;
      g += J.transpose() * r;
    }
    const Eigen::LDLT<Mat3> ldlt(H);
    if (ldlt.info() != Eigen::Success) break;
    const Vec3 step = -ldlt.solve(g);
    if (!step.allFinite()) break;
    const Vec3 p_new = p + step;
    const double cost_new = reprojection_cost(T_cam_world, xy, p_new);
    if (!(cost_new < cost)) break;  // converged to within rounding
    p = p_new;
    cost = cost_new;
    if (step.norm() <= kRelativeStepTolerance * p.norm()) break;
  }
  *p_world = p;
  return true;
}

}  // namespace uno
