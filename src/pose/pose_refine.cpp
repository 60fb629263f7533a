#include "pose/pose_refine.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Cholesky>

#include "pose/reprojection_jacobian.hpp"
#include "pose/robust_loss.hpp"

namespace uno {
namespace {

using Mat6 = Eigen::Matrix<double, 6, 6>;

constexpr double kInitialDamping = 1e-4;
constexpr double kMinDamping = 1e-10;
constexpr double kMaxDamping = 1e8;
constexpr double kDampingFactor = 10.0;
constexpr int kMaxDampingRetries = 8;
// A selected point behind the camera costs as much as a residual this large
// (normalised units, ~ the image width): moving points behind the camera
// must never look like an improvement.
constexpr double kBehindCameraResidual_norm = 1.0;
// Convergence: step length in the tangent space (m and rad), relative cost decrease.
constexpr double kStepTolerance = 1e-10;
constexpr double kRelativeCostTolerance = 1e-10;
// Absolute floor of the cost decrease worth pursuing (squared normalised
// units; residuals of 1e-12 rad): ends the iteration on noise-free data.
constexpr double kAbsoluteCostTolerance = 1e-24;
// Reciprocal condition of the undamped normal matrix below which some
// direction of the pose is unobservable (e.g. collinear points).
constexpr double kMinHessianConditioning = 1e-12;
// Keeps damping meaningful for a (locally) zero diagonal entry.
constexpr double kMinDampedDiagonal = 1e-12;
constexpr int kMinObservations = 3;  // 6 unknowns, two equations per point

struct Linearization {
  Mat6 H = Mat6::Zero();
  Vec6 g = Vec6::Zero();
  int used = 0;
};

// R p + t spelled out: GCC does not inline Eigen's fixed-size product at
// -O2 and this is the innermost loop of every refinement.
inline Vec3 transform_point(const SE3& T, const Vec3& p) {
  const Mat3& R = T.rotation();
  const Vec3& t = T.translation();
  return Vec3(R(0, 0) * p.x() + R(0, 1) * p.y() + R(0, 2) * p.z() + t.x(),
              R(1, 0) * p.x() + R(1, 1) * p.y() + R(1, 2) * p.z() + t.y(),
              R(2, 0) * p.x() + R(2, 1) * p.y() + R(2, 2) * p.z() + t.z());
}

double robust_cost(std::span<const Vec3> p_world, std::span<const Vec2> xy, std::span<const std::uint8_t> mask,
                   const SE3& T, const HuberLoss& loss) {
  const double behind_cost = loss.cost(kBehindCameraResidual_norm * kBehindCameraResidual_norm);
  double cost = 0.0;
  for (std::size_t i = 0; i < p_world.size(); ++i) {
    if (mask[i] == 0) continue;
    const Vec3 p_cam = transform_point(T, p_world[i]);
    cost += is_projectable(p_cam) ? loss.cost((project_normalized(p_cam) - xy[i]).squaredNorm()) : behind_cost;
  }
  return cost;
}

// H += w J^T J on the upper triangle only (the lower one is mirrored once
// per linearisation): 21 instead of 36 entries per observation.
void add_weighted_outer_upper(const Mat26& J, double w, Mat6* H) {
  for (int a = 0; a < 6; ++a) {
    const double wa0 = w * J(0, a), wa1 = w * J(1, a);
    for (int b = a; b < 6; ++b) (*H)(a, b) += wa0 * J(0, b) + wa1 * J(1, b);
  }
}

// IRLS normal equations at T (weights rho'(|r|^2) from the current residuals).
Linearization linearize(std::span<const Vec3> p_world, std::span<const Vec2> xy, std::span<const std::uint8_t> mask,
                        const SE3& T, const HuberLoss& loss) {
  Linearization lin;
  for (std::size_t i = 0; i < p_world.size(); ++i) {
    if (mask[i] == 0) continue;
    const Vec3 p_cam = transform_point(T, p_world[i]);
    if (!is_projectable(p_cam)) continue;
    const Vec2 r = project_normalized(p_cam) - xy[i];
    const Mat26 J = reprojection_jacobian_pose(p_cam);
    const double w = loss.weight(r.squaredNorm());
    add_weighted_outer_upper(J, w, &lin.H);
    lin.g.noalias() += w * (J.transpose() * r);
    ++lin.used;
  }
  lin.H.triangularView<Eigen::StrictlyLower>() = lin.H.transpose();
  return lin;
}

// The pivots of a pivoted LDLT of a positive semi-definite matrix reveal its
// rank (and, unlike a general eigensolver, need no dynamic workspace).
bool well_conditioned(const Mat6& H) {
  const Eigen::LDLT<Mat6> ldlt(H);
  if (ldlt.info() != Eigen::Success) return false;
  const Vec6 d = ldlt.vectorD();
  return d.maxCoeff() > 0.0 && d.minCoeff() > kMinHessianConditioning * d.maxCoeff();
}

RefineSummary fail(RefineSummary s, const char* reason) {
  s.ok = false;
  s.reason = reason;
  return s;
}

}  // namespace

RefineSummary refine_pose(std::span<const Vec3> p_world, std::span<const Vec2> xy,
                          std::span<const std::uint8_t> use_mask, const SE3& T_cam_world_init,
                          const RefineOptions& options) {
  RefineSummary s;
  s.T_cam_world = T_cam_world_init;
  if (p_world.size() != xy.size() || use_mask.size() != p_world.size()) return fail(s, "mismatched input sizes");
  if (!(options.huber_delta_norm > 0.0)) return fail(s, "huber_delta_norm must be > 0");
  const HuberLoss loss(options.huber_delta_norm);

  SE3 T = T_cam_world_init;
  double cost = robust_cost(p_world, xy, use_mask, T, loss);
  double damping = kInitialDamping;
  Linearization lin;
  // Own LM loop, not minimize_lm: damping retries per linearisation behind a predicted-decrease test, a damping floor
  // and step/cost convergence tests, none of which minimize_lm has (switching would change the results).
  for (s.iterations = 0; s.iterations < options.max_iterations && !s.converged; ++s.iterations) {
    lin = linearize(p_world, xy, use_mask, T, loss);
    if (lin.used < kMinObservations) return fail(s, "fewer than 3 points in front of the camera");
    bool improved = false;
    for (int retry = 0; retry < kMaxDampingRetries && !improved && !s.converged; ++retry) {
      Mat6 A = lin.H;
      for (int k = 0; k < 6; ++k) A(k, k) += damping * std::max(lin.H(k, k), kMinDampedDiagonal);
      const Vec6 step = -A.ldlt().solve(lin.g);
      if (!step.allFinite()) break;
      // The cost is sum rho(|r|^2): gradient 2 g, Gauss-Newton Hessian 2 H.
      const double predicted_decrease = -(2.0 * lin.g.dot(step) + step.dot(lin.H * step));
      if (predicted_decrease <= kRelativeCostTolerance * cost + kAbsoluteCostTolerance) {
        s.converged = true;  // the quadratic model promises nothing worth a cost evaluation
        break;
      }
      SE3 T_new = SE3::exp(step) * T;
      T_new.normalize();
      const double cost_new = robust_cost(p_world, xy, use_mask, T_new, loss);
      if (cost_new < cost) {
        improved = true;
        s.converged = step.norm() <= kStepTolerance || (cost - cost_new) <= kRelativeCostTolerance * cost;
        T = T_new;
        cost = cost_new;
        damping = std::max(damping / kDampingFactor, kMinDamping);
      } else {
        damping *= kDampingFactor;
        if (damping > kMaxDamping) break;
      }
    }
    // No damped step lowers the cost: T is a minimum to working precision.
    if (!improved) s.converged = true;
  }

  // The last linearisation (at T, or one accepted step before it) decides
  // observability: re-linearising only for this would cost a full pass.
  s.T_cam_world = T;
  s.robust_cost = cost;
  s.used_points = lin.used;
  if (s.iterations == 0) return fail(s, "max_iterations must be >= 1");
  if (!well_conditioned(lin.H)) return fail(s, "pose not observable (singular normal equations)");
  s.ok = T.rotation().allFinite() && T.translation().allFinite();
  if (!s.ok) s.reason = "non-finite pose";
  return s;
}

}  // namespace uno
