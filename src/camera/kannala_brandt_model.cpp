#include "camera/kannala_brandt_model.hpp"

#include <cmath>
#include <numbers>

#include "core/det_math.hpp"

namespace uno::camera {
namespace {

constexpr int kFoldScanSteps = 20000;
constexpr int kFoldBisectionIterations = 100;

constexpr int kSolveMaxIterations = 100;
constexpr double kSolveStepTol = 1e-16;
constexpr double kSolveAcceptResidual = 1e-12;

// Below this angle g(theta) = theta_d / sin(theta) and its derivative are
// evaluated by their Taylor series: the closed form cancels catastrophically
// there. The truncation error at the switch is ~1e-17.
constexpr double kSeriesMaxTheta = 1e-3;

double theta_d_slope(const KannalaBrandtCoeffs& c, double theta) {
  double slope = 0.0;
  kb_theta_d(c, theta, &slope);
  return slope;
}

// d/dtheta of g(theta) = theta_d(theta) / sin(theta), which is smooth at
// theta = 0 (g(0) = 1, g'(0) = 0). sin and cos come from the ray so that
// they keep full relative precision near pi too.
double g_slope(const KannalaBrandtCoeffs& c, double theta, double sin_theta, double cos_theta) {
  if (theta < kSeriesMaxTheta) {
    // theta / sin(theta) = 1 + t/6 + 7 t^2/360 + O(t^3), t = theta^2.
    const double a1 = c.k1 + 1.0 / 6.0;
    const double a2 = c.k2 + c.k1 / 6.0 + 7.0 / 360.0;
    return theta * (2.0 * a1 + 4.0 * a2 * theta * theta);
  }
  double dthetad = 0.0;
  const double theta_d = kb_theta_d(c, theta, &dthetad);
  return (dthetad * sin_theta - theta_d * cos_theta) / (sin_theta * sin_theta);
}

}  // namespace

KannalaBrandtCoeffs kannala_brandt_coeffs(const CameraIntrinsics& k) {
  return {k.dist[0], k.dist[1], k.dist[2], k.dist[3]};
}

double kb_theta_d(const KannalaBrandtCoeffs& c, double theta_rad, double* dthetad_dtheta) {
  const double t = theta_rad * theta_rad;
  const double poly = 1.0 + t * (c.k1 + t * (c.k2 + t * (c.k3 + t * c.k4)));
  if (dthetad_dtheta != nullptr) {
    *dthetad_dtheta = 1.0 + t * (3.0 * c.k1 + t * (5.0 * c.k2 + t * (7.0 * c.k3 + t * 9.0 * c.k4)));
  }
  return theta_rad * poly;
}

double kb_max_theta(const KannalaBrandtCoeffs& c) {
  const double step = std::numbers::pi / kFoldScanSteps;
  for (int i = 1; i <= kFoldScanSteps; ++i) {
    double hi = i * step;
    if (theta_d_slope(c, hi) > 0.0) continue;
    double lo = hi - step;
    for (int j = 0; j < kFoldBisectionIterations; ++j) {
      const double mid = 0.5 * (lo + hi);
      if (theta_d_slope(c, mid) > 0.0) {
        lo = mid;
      } else {
        hi = mid;
      }
    }
    return lo;
  }
  return std::numbers::pi;
}

bool kb_distort_ray(const KannalaBrandtCoeffs& c, double max_theta_rad, const Vec3& p_cam, Vec2* xy_d,
                    Mat23* J_xyd_p) {
  const double x = p_cam.x();
  const double y = p_cam.y();
  const double z = p_cam.z();
  const double r2 = x * x + y * y;
  const double r = std::sqrt(r2);
  const double theta = det_atan2(r, z);
  if (!(theta < max_theta_rad) || !std::isfinite(r2 + z * z)) return false;

  if (r == 0.0) {
    // On the optical axis, in front (theta = 0 < max_theta rules out
    // behind): the model is the pinhole one to first order.
    if (!(z > 0.0)) return false;
    *xy_d = Vec2::Zero();
    if (J_xyd_p != nullptr) *J_xyd_p << 1.0 / z, 0.0, 0.0, 0.0, 1.0 / z, 0.0;
    return true;
  }

  // xy_d = (x, y) * s with s = theta_d / r = g(theta) / rho.
  const double s = kb_theta_d(c, theta, nullptr) / r;
  *xy_d = Vec2(x * s, y * s);
  if (J_xyd_p != nullptr) {
    const double rho2 = r2 + z * z;
    const double rho = std::sqrt(rho2);
    const double dg = g_slope(c, theta, r / rho, z / rho);
    // grad s = g'(theta) / rho * grad theta - s / rho^2 * p,
    // grad theta = (z x / (r rho^2), z y / (r rho^2), -r / rho^2).
    const double a = dg / rho / rho2;
    const Vec3 grad_s(a * z * x / r - s * x / rho2, a * z * y / r - s * y / rho2, -a * r - s * z / rho2);
    *J_xyd_p << s + x * grad_s.x(), x * grad_s.y(), x * grad_s.z(),  //
        y * grad_s.x(), s + y * grad_s.y(), y * grad_s.z();
  }
  return true;
}

bool kb_solve_theta(const KannalaBrandtCoeffs& c, double max_theta_rad, double theta_d, double* theta_rad) {
  if (!(theta_d >= 0.0)) return false;
  if (theta_d == 0.0) {
    *theta_rad = 0.0;
    return true;
  }
  // theta_d grows on [0, max_theta): outside its range there is no ray.
  if (!(kb_theta_d(c, max_theta_rad, nullptr) > theta_d)) return false;

  double lo = 0.0;
  double hi = max_theta_rad;
  // theta_d ~ theta near the axis: a good first guess wherever it is in range.
  double theta = theta_d < hi ? theta_d : 0.5 * hi;
  double residual = 0.0;
  for (int it = 0; it < kSolveMaxIterations; ++it) {
    double slope = 0.0;
    residual = kb_theta_d(c, theta, &slope) - theta_d;
    if (residual == 0.0) break;
    if (residual > 0.0) {
      hi = theta;
    } else {
      lo = theta;
    }
    double next = theta - residual / slope;
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const bool converged = std::abs(next - theta) <= kSolveStepTol * (1.0 + theta);
    theta = next;
    if (converged) {
      residual = kb_theta_d(c, theta, nullptr) - theta_d;
      break;
    }
  }
  if (!(std::abs(residual) <= kSolveAcceptResidual * (1.0 + theta_d))) return false;
  *theta_rad = theta;
  return true;
}

bool kb_unproject_plane(const KannalaBrandtCoeffs& c, double max_theta_rad, const Vec2& xy_d, Vec3* bearing) {
  const double theta_d = xy_d.norm();
  double theta = 0.0;
  if (!kb_solve_theta(c, max_theta_rad, theta_d, &theta)) return false;
  if (theta_d == 0.0) {
    *bearing = Vec3(0.0, 0.0, 1.0);
    return true;
  }
  double sin_theta, cos_theta;
  det_sincos(theta, &sin_theta, &cos_theta);
  const double radial = sin_theta / theta_d;
  *bearing = Vec3(xy_d.x() * radial, xy_d.y() * radial, cos_theta);
  return true;
}

}  // namespace uno::camera
