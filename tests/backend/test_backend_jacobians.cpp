// The back-end's analytic Jacobians against central differences of the
// residuals, perturbing poses on the left (T' = exp(xi) T) as uno does.
#include <gtest/gtest.h>

#include "backend/depth_prior_residual.hpp"
#include "backend/geometric_residual.hpp"
#include "backend/inverse_depth_reprojection.hpp"
#include "bundle_scene.hpp"

namespace uno {
namespace {

constexpr double kStep = 1e-6;
constexpr double kRelTolerance = 1e-6;

// |a - b| <= tol * max(1, |b|_max), entry-wise.
template <typename A, typename B>
void expect_near_rel(const A& analytic, const B& numeric, const char* what) {
  const double scale = std::max(1.0, numeric.cwiseAbs().maxCoeff());
  EXPECT_LE((analytic - numeric).cwiseAbs().maxCoeff(), kRelTolerance * scale)
      << what << "\nanalytic\n" << analytic << "\nnumeric\n" << numeric;
}

struct HostAndTarget {
  SE3 T_host_world;
  SE3 T_target_world;
};

// A host pose near the origin and a target a small motion away from it.
HostAndTarget host_and_target(Prng& prng) {
  Vec6 xi_w;
  xi_w.head<3>() = 0.5 * test::unit_vector(prng);
  xi_w.tail<3>() = 0.2 * test::unit_vector(prng);
  const SE3 T_host_world = SE3::exp(xi_w);
  Vec6 xi_rel;
  xi_rel.head<3>() = test::uniform_vec3(prng, Vec3(-0.4, -0.2, -0.3), Vec3(0.4, 0.2, 0.3));
  xi_rel.tail<3>() = 0.1 * test::unit_vector(prng);
  return {T_host_world, SE3::exp(xi_rel) * T_host_world};
}

TEST(BackendJacobians, InverseDepthReprojectionMatchesNumeric) {
  Prng prng(11);
  for (int trial = 0; trial < 50; ++trial) {
    const auto [T_host_world, T_target_world] = host_and_target(prng);
    const Vec2 xy_host = test::uniform_vec2(prng, -0.5, 0.5);
    const double inv_depth = prng.uniform_in(0.1, 0.5);
    const Vec2 xy_obs = test::uniform_vec2(prng, -0.5, 0.5);

    auto residual = [&](const SE3& T_tw, const SE3& T_hw, double rho) {
      Vec2 r;
      EXPECT_TRUE(inverse_depth_residual(T_tw * T_hw.inverse(), xy_host, rho, xy_obs, &r));
      return r;
    };
    InverseDepthLinearization lin;
    ASSERT_TRUE(linearize_inverse_depth(T_target_world * T_host_world.inverse(), xy_host, inv_depth, xy_obs, &lin));
    EXPECT_LE((lin.residual - residual(T_target_world, T_host_world, inv_depth)).norm(), 1e-14);

    Mat26 J_target_num, J_host_num;
    for (int d = 0; d < 6; ++d) {
      const Vec6 e = kStep * Vec6::Unit(d);
      J_target_num.col(d) = (residual(SE3::exp(e) * T_target_world, T_host_world, inv_depth) -
                             residual(SE3::exp(-e) * T_target_world, T_host_world, inv_depth)) / (2 * kStep);
      J_host_num.col(d) = (residual(T_target_world, SE3::exp(e) * T_host_world, inv_depth) -
                           residual(T_target_world, SE3::exp(-e) * T_host_world, inv_depth)) / (2 * kStep);
    }
    const Vec2 J_rho_num = (residual(T_target_world, T_host_world, inv_depth + kStep) -
                            residual(T_target_world, T_host_world, inv_depth - kStep)) / (2 * kStep);
    expect_near_rel(lin.J_target, J_target_num, "target pose");
    expect_near_rel(lin.J_host, J_host_num, "host pose");
    expect_near_rel(lin.J_inv_depth, J_rho_num, "inverse depth");
  }
}

TEST(BackendJacobians, DepthPriorMatchesNumeric) {
  Prng prng(12);
  for (int trial = 0; trial < 50; ++trial) {
    const double prior = prng.uniform_in(0.5, 20.0);
    const double A = prng.uniform_in(0.3, 3.0);
    const double B = prng.uniform_in(-1.0, 1.0);
    const double rho = prng.uniform_in(0.05, 1.0);
    const double weight = prng.uniform_in(0.1, 10.0);
    auto r = [&](double inv_depth, double a, double b) {
      DepthPriorLinearization lin;
      EXPECT_TRUE(linearize_depth_prior(inv_depth, prior, a, b, weight, &lin));
      return lin.residual;
    };
    DepthPriorLinearization lin;
    if (!linearize_depth_prior(rho, prior, A, B, weight, &lin)) continue;  // A d^ + B <= 0 drawn
    const Eigen::Vector3d analytic(lin.J_inv_depth, lin.J_affine.x(), lin.J_affine.y());
    const Eigen::Vector3d numeric((r(rho + kStep, A, B) - r(rho - kStep, A, B)) / (2 * kStep),
                                  (r(rho, A + kStep, B) - r(rho, A - kStep, B)) / (2 * kStep),
                                  (r(rho, A, B + kStep) - r(rho, A, B - kStep)) / (2 * kStep));
    expect_near_rel(analytic, numeric, "depth prior");
  }
  DepthPriorLinearization lin;
  EXPECT_FALSE(linearize_depth_prior(0.2, 1.0, 0.5, -0.6, 1.0, &lin));  // m = -0.1 m
}

TEST(BackendJacobians, GeometricMatchesNumeric) {
  Prng prng(13);
  for (int trial = 0; trial < 50; ++trial) {
    const auto [T_host_world, T_target_world] = host_and_target(prng);
    const GeometricSamples s{test::uniform_vec2(prng, -0.5, 0.5), prng.uniform_in(1.0, 10.0),
                             prng.uniform_in(1.0, 10.0)};
    const double A_h = prng.uniform_in(0.3, 3.0), B_h = prng.uniform_in(-0.2, 0.2);
    const double A_t = prng.uniform_in(0.3, 3.0), B_t = prng.uniform_in(-0.2, 0.2);
    auto r = [&](const SE3& T_tw, const SE3& T_hw, double ah, double bh, double at, double bt) {
      double v = 0.0;
      EXPECT_TRUE(geometric_residual(T_tw * T_hw.inverse(), s, ah, bh, at, bt, &v));
      return v;
    };
    GeometricLinearization lin;
    ASSERT_TRUE(linearize_geometric(T_target_world * T_host_world.inverse(), s, A_h, B_h, A_t, B_t, &lin));
    EXPECT_NEAR(lin.residual, r(T_target_world, T_host_world, A_h, B_h, A_t, B_t), 1e-15);
    // The loss library's definition, on the depths worked out by hand.
    const Vec3 P = T_target_world * T_host_world.inverse() *
                   ((A_h * s.prior_host + B_h) * Vec3(s.xy_host.x(), s.xy_host.y(), 1.0));
    EXPECT_NEAR(std::abs(lin.residual), loss::geometric_error(P.z(), A_t * s.prior_target + B_t), 1e-15);
    Eigen::Matrix<double, 1, 6> J_target_num, J_host_num;
    for (int d = 0; d < 6; ++d) {
      const Vec6 e = kStep * Vec6::Unit(d);
      J_target_num(d) = (r(SE3::exp(e) * T_target_world, T_host_world, A_h, B_h, A_t, B_t) -
                         r(SE3::exp(-e) * T_target_world, T_host_world, A_h, B_h, A_t, B_t)) /
                        (2 * kStep);
      J_host_num(d) = (r(T_target_world, SE3::exp(e) * T_host_world, A_h, B_h, A_t, B_t) -
                       r(T_target_world, SE3::exp(-e) * T_host_world, A_h, B_h, A_t, B_t)) /
                      (2 * kStep);
    }
    const SE3& Tt = T_target_world;
    const SE3& Th = T_host_world;
    const Eigen::Matrix<double, 1, 2> J_ah_num(
        (r(Tt, Th, A_h + kStep, B_h, A_t, B_t) - r(Tt, Th, A_h - kStep, B_h, A_t, B_t)) / (2 * kStep),
        (r(Tt, Th, A_h, B_h + kStep, A_t, B_t) - r(Tt, Th, A_h, B_h - kStep, A_t, B_t)) / (2 * kStep));
    const Eigen::Matrix<double, 1, 2> J_at_num(
        (r(Tt, Th, A_h, B_h, A_t + kStep, B_t) - r(Tt, Th, A_h, B_h, A_t - kStep, B_t)) / (2 * kStep),
        (r(Tt, Th, A_h, B_h, A_t, B_t + kStep) - r(Tt, Th, A_h, B_h, A_t, B_t - kStep)) / (2 * kStep));
    expect_near_rel(lin.J_target, J_target_num, "geometric target pose");
    expect_near_rel(lin.J_host, J_host_num, "geometric host pose");
    expect_near_rel(lin.J_affine_host, J_ah_num, "geometric host affine");
    expect_near_rel(lin.J_affine_target, J_at_num, "geometric target affine");
  }
  double r = 0.0;
  EXPECT_FALSE(geometric_residual(SE3(), GeometricSamples{Vec2::Zero(), 1.0, 1.0}, 0.5, -0.6, 1.0, 0.0, &r));
}

}  // namespace
}  // namespace uno
