#include "camera/radtan_model.hpp"

#include <cmath>
#include <limits>

namespace uno::camera {
namespace {

// The fold search covers undistorted radii up to 20 (87 degrees off axis),
// beyond any field of view a radtan calibration can describe.
constexpr double kFoldScanMaxRadius = 20.0;
constexpr int kFoldScanSteps = 20000;
constexpr int kFoldBisectionIterations = 100;

// Gauss-Newton on a square system is Newton's method; the step halvings
// keep it descending when the first steps overshoot near the fold.
constexpr int kUndistortMaxIterations = 30;
constexpr int kUndistortMaxStepHalvings = 12;
// Residuals (image-plane units, relative to 1 + |xy_d|): iterate down to
// round-off, accept anything below the acceptance bound.
constexpr double kUndistortConvergedResidual = 1e-16;
constexpr double kUndistortAcceptResidual = 1e-12;

// d r_d / d r of the radial part, as a function of s = r^2.
double radial_slope(const RadTanCoeffs& c, double s) {
  return 1.0 + s * (3.0 * c.k1 + s * (5.0 * c.k2 + s * 7.0 * c.k3));
}

}  // namespace

RadTanCoeffs radtan_coeffs(const CameraIntrinsics& k) {
  return {k.dist[0], k.dist[1], k.dist[2], k.dist[3], k.dist[4]};
}

Vec2 radtan_distort(const RadTanCoeffs& c, const Vec2& xy, Mat22* J_xyd_xy) {
  const double x = xy.x();
  const double y = xy.y();
  const double x2 = x * x;
  const double y2 = y * y;
  const double xy2 = 2.0 * x * y;
  const double r2 = x2 + y2;
  const double radial = 1.0 + r2 * (c.k1 + r2 * (c.k2 + r2 * c.k3));
  const Vec2 xy_d(x * radial + c.p1 * xy2 + c.p2 * (r2 + 2.0 * x2),
                  y * radial + c.p1 * (r2 + 2.0 * y2) + c.p2 * xy2);
  if (J_xyd_xy != nullptr) {
    const double dradial_dr2 = c.k1 + r2 * (2.0 * c.k2 + r2 * 3.0 * c.k3);
    const double off_diagonal = xy2 * dradial_dr2 + 2.0 * (c.p1 * x + c.p2 * y);
    *J_xyd_xy << radial + 2.0 * x2 * dradial_dr2 + 2.0 * c.p1 * y + 6.0 * c.p2 * x, off_diagonal,  //
        off_diagonal, radial + 2.0 * y2 * dradial_dr2 + 6.0 * c.p1 * y + 2.0 * c.p2 * x;
  }
  return xy_d;
}

double radtan_max_radius(const RadTanCoeffs& c) {
  const double step = kFoldScanMaxRadius / kFoldScanSteps;
  for (int i = 1; i <= kFoldScanSteps; ++i) {
    double hi = i * step;
    if (radial_slope(c, hi * hi) > 0.0) continue;
    double lo = hi - step;
    for (int j = 0; j < kFoldBisectionIterations; ++j) {
      const double mid = 0.5 * (lo + hi);
      if (radial_slope(c, mid * mid) > 0.0) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    return lo;
  }
  return std::numeric_limits<double>::infinity();
}

bool radtan_in_domain(double max_radius, const Vec2& xy, const Mat22& J_xyd_xy) {
  return xy.squaredNorm() < max_radius * max_radius && J_xyd_xy.determinant() > 0.0;
}

bool radtan_undistort(const RadTanCoeffs& c, double max_radius, const Vec2& xy_d, Vec2* xy) {
  const double scale = 1.0 + xy_d.norm();
  // Near the centre the distortion is a small perturbation of the identity,
  // so the distorted point itself is the natural first guess; it is pulled
  // inside the domain when it lies beyond the fold.
  Vec2 x = xy_d;
  if (x.norm() >= max_radius) x *= 0.5 * max_radius / x.norm();

  Mat22 J;
  Vec2 residual = radtan_distort(c, x, &J) - xy_d;
  if (!radtan_in_domain(max_radius, x, J)) return false;
  double cost = residual.squaredNorm();
  for (int it = 0; it < kUndistortMaxIterations; ++it) {
    if (std::sqrt(cost) <= kUndistortConvergedResidual * scale) break;
    const double det = J.determinant();
    Mat22 J_inv;
    J_inv << J(1, 1), -J(0, 1), -J(1, 0), J(0, 0);
    const Vec2 step = -(J_inv * residual) / det;

    bool improved = false;
    double alpha = 1.0;
    for (int h = 0; h <= kUndistortMaxStepHalvings && !improved; ++h, alpha *= 0.5) {
      const Vec2 x_try = x + alpha * step;
      Mat22 J_try;
      const Vec2 residual_try = radtan_distort(c, x_try, &J_try) - xy_d;
      const double cost_try = residual_try.squaredNorm();
      if (radtan_in_domain(max_radius, x_try, J_try) && cost_try < cost) {
        x = x_try;
        J = J_try;
        residual = residual_try;
        cost = cost_try;
        improved = true;
      }
    }
    // No descent left: either at round-off (accepted below) or stuck.
    if (!improved) break;
  }
  if (!(std::sqrt(cost) <= kUndistortAcceptResidual * scale)) return false;
  *xy = x;
  return true;
}

}  // namespace uno::camera
