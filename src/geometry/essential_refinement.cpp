#include "geometry/essential_refinement.hpp"

#include <cmath>

#include "geometry/eigen_dense.hpp"
#include "geometry/robust_correspondences.hpp"

namespace uno {
namespace {

class SampsonProblem {
 public:
  using State = PoseCandidate;
  static constexpr int kDim = 5;  // 3 rotation + 2 on the sphere of t
  using MatD = Eigen::Matrix<double, kDim, kDim>;
  using VecD = Eigen::Matrix<double, kDim, 1>;

  SampsonProblem(std::span<const Vec3> x_ref, std::span<const Vec3> x_cur, std::span<const std::uint8_t> mask,
                 double cauchy_scale)
      : pairs_(x_ref, x_cur, mask, cauchy_scale) {}

  double cost(const State& s) const {
    const Mat3 E = essential_from_pose(s.R_cur_ref, s.t_cur_ref);
    double c = 0;
    pairs_.for_each([&](const Vec3& xr, const Vec3& xc) { c += pairs_.loss(essential_sampson_sq(E, xr, xc)); });
    return 0.5 * c;
  }

  double linearize(const State& s, MatD& JtJ, VecD& Jtr) const {
    const Mat3& R = s.R_cur_ref;
    const Vec3& t = s.t_cur_ref;
    const Mat3 E = essential_from_pose(R, t);
    Vec3 b1, b2;
    tangent_basis(t, b1, b2);
    // dE/d(parameter k): R <- R exp(phi) gives [t]x R [e_k]x; t <- t + b_m delta gives [b_m]x R.
    Mat3 dE[kDim];
    const Mat3 tR = hat(t) * R;
    for (int k = 0; k < 3; ++k) dE[k] = tR * hat(Vec3::Unit(k));
    dE[3] = hat(b1) * R;
    dE[4] = hat(b2) * R;

    JtJ.setZero();
    Jtr.setZero();
    double c = 0;
    pairs_.for_each([&](const Vec3& xr, const Vec3& xc) {
      // r = e / sqrt(D), e = xc^T E xr, D = |(E xr)_xy|^2 + |(E^T xc)_xy|^2.
      const Vec3 a = E * xr;
      const Vec3 b = E.transpose() * xc;
      const double D = a.x() * a.x() + a.y() * a.y() + b.x() * b.x() + b.y() * b.y();
      if (!(D > kMinDenominator)) return;
      const double inv_sqrt_D = 1.0 / std::sqrt(D);
      const double e = xc.dot(a);
      const double r = e * inv_sqrt_D;
      const double k3 = e * inv_sqrt_D * inv_sqrt_D * inv_sqrt_D;
      const Vec3 a_xy(a.x(), a.y(), 0.0);
      const Vec3 b_xy(b.x(), b.y(), 0.0);
      VecD J;
      for (int k = 0; k < kDim; ++k) {
        const Vec3 dE_xr = dE[k] * xr;
        const Vec3 dEt_xc = dE[k].transpose() * xc;
        // dD/dk = 2 (a_xy . dE xr + b_xy . dE^T xc)
        J(k) = inv_sqrt_D * xc.dot(dE_xr) - k3 * (a_xy.dot(dE_xr) + b_xy.dot(dEt_xc));
      }
      // Iteratively reweighted: the Cauchy weight rho'(r^2) on r's Gauss-Newton terms.
      const double w = pairs_.weight(r * r);
      JtJ += w * J * J.transpose();
      Jtr += w * J * r;
      c += pairs_.loss(r * r);
    });
    return 0.5 * c;
  }

  State retract(const State& s, const VecD& delta) const {
    Vec3 b1, b2;
    tangent_basis(s.t_cur_ref, b1, b2);
    State out;
    out.R_cur_ref = s.R_cur_ref * so3_exp(delta.head<3>());
    out.t_cur_ref = (s.t_cur_ref + delta(3) * b1 + delta(4) * b2).normalized();
    return out;
  }

 private:
  static constexpr double kMinDenominator = 1e-300;
  RobustCorrespondences pairs_;
};

}  // namespace

void tangent_basis(const Vec3& t, Vec3& b1, Vec3& b2) {
  // Cross with the axis least aligned with t: well conditioned and a pure
  // function of t, so linearize() and retract() agree.
  int axis = 0;
  if (std::abs(t.y()) < std::abs(t(axis))) axis = 1;
  if (std::abs(t.z()) < std::abs(t(axis))) axis = 2;
  b1 = t.cross(Vec3::Unit(axis)).normalized();
  b2 = t.cross(b1);
}

LmSummary refine_essential_pose(std::span<const Vec3> x_ref, std::span<const Vec3> x_cur,
                                std::span<const std::uint8_t> mask, PoseCandidate& pose, const LmOptions& options,
                                double cauchy_scale) {
  const SampsonProblem problem(x_ref, x_cur, mask, cauchy_scale);
  return minimize_lm(problem, pose, options);
}

}  // namespace uno
