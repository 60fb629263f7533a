// Analytic Jacobians of project() and distort() against central differences.
#include <cmath>
#include <numbers>
#include <vector>

#include <gtest/gtest.h>

#include "test_cameras.hpp"
#include "uno/camera/camera.hpp"

namespace uno {
namespace {

constexpr int kGridStepPx = 24;
// Central differences are accurate to ~h^2 (truncation) + eps/h (round-off):
// a relative step of 1e-6 keeps both near 1e-10, far below the tolerance.
constexpr double kRelativeStep = 1e-6;
constexpr double kRelativeTol = 1e-6;

template <int Rows, int Cols, typename F>
Eigen::Matrix<double, Rows, Cols> numeric_jacobian(const F& f, const Eigen::Matrix<double, Cols, 1>& x, double h) {
  Eigen::Matrix<double, Rows, Cols> J;
  for (int i = 0; i < Cols; ++i) {
    Eigen::Matrix<double, Cols, 1> plus = x;
    Eigen::Matrix<double, Cols, 1> minus = x;
    plus[i] += h;
    minus[i] -= h;
    J.col(i) = (f(plus) - f(minus)) / (2.0 * h);
  }
  return J;
}

// Rays to test at: a grid over the image (several depths), points close to
// the optical axis on both sides of the KB series switch, and the axis itself.
std::vector<Vec3> test_points(const Camera& camera) {
  std::vector<Vec3> points;
  for (const Vec2& uv : test::pixel_grid(camera, kGridStepPx)) {
    Vec3 bearing;
    if (!camera.unproject(uv, &bearing)) continue;
    points.push_back(0.7 * bearing);
    points.push_back(12.0 * bearing);
  }
  for (double r : {1e-7, 1e-4, 9.99e-4, 1.001e-3, 1e-2}) {
    points.emplace_back(r, 0.0, 1.0);
    points.emplace_back(-0.6 * r, 0.8 * r, 2.0);
  }
  points.emplace_back(0.0, 0.0, 1.5);
  return points;
}

class CameraJacobian : public ::testing::TestWithParam<test::NamedIntrinsics> {
 protected:
  Camera camera_ = test::make_camera(GetParam().intrinsics);
};

TEST_P(CameraJacobian, ProjectMatchesCentralDifferences) {
  const auto project = [this](const Vec3& p) {
    Vec2 uv;
    EXPECT_TRUE(camera_.project(p, &uv)) << p.transpose();
    return uv;
  };
  for (const Vec3& p : test_points(camera_)) {
    Vec2 uv;
    Mat23 J_uv_p;
    ASSERT_TRUE(camera_.project(p, &uv, &J_uv_p)) << p.transpose();
    const Mat23 J_numeric = numeric_jacobian<2, 3>(project, p, kRelativeStep * p.norm());
    EXPECT_LE((J_uv_p - J_numeric).norm(), kRelativeTol * J_uv_p.norm())
        << "p " << p.transpose() << "\nanalytic\n" << J_uv_p << "\nnumeric\n" << J_numeric;
    // The Jacobian must not depend on whether it was asked for.
    Vec2 uv_only;
    ASSERT_TRUE(camera_.project(p, &uv_only));
    EXPECT_EQ(uv_only, uv);
  }
}

TEST_P(CameraJacobian, DistortMatchesCentralDifferences) {
  const auto distort = [this](const Vec2& xy) {
    Vec2 uv;
    EXPECT_TRUE(camera_.distort(xy, &uv)) << xy.transpose();
    return uv;
  };
  for (const Vec3& p : test_points(camera_)) {
    if (p.z() <= 0.0) continue;
    const Vec2 xy = p.head<2>() / p.z();
    Vec2 uv;
    Mat22 J_uv_xy;
    ASSERT_TRUE(camera_.distort(xy, &uv, &J_uv_xy)) << xy.transpose();
    const Mat22 J_numeric = numeric_jacobian<2, 2>(distort, xy, kRelativeStep * (1.0 + xy.norm()));
    EXPECT_LE((J_uv_xy - J_numeric).norm(), kRelativeTol * J_uv_xy.norm())
        << "xy " << xy.transpose() << "\nanalytic\n" << J_uv_xy << "\nnumeric\n" << J_numeric;
  }
}

TEST_P(CameraJacobian, ProjectJacobianIsTheChainOfDistortAndCentralProjection) {
  for (const Vec3& p : test_points(camera_)) {
    if (p.z() <= 0.0) continue;
    Vec2 uv;
    Mat23 J_uv_p;
    ASSERT_TRUE(camera_.project(p, &uv, &J_uv_p));
    const Vec2 xy = p.head<2>() / p.z();
    Vec2 uv_from_plane;
    Mat22 J_uv_xy;
    ASSERT_TRUE(camera_.distort(xy, &uv_from_plane, &J_uv_xy));
    Mat23 J_xy_p;
    J_xy_p << 1.0 / p.z(), 0.0, -xy.x() / p.z(), 0.0, 1.0 / p.z(), -xy.y() / p.z();
    EXPECT_LT((uv_from_plane - uv).norm(), 1e-9);
    EXPECT_LE((J_uv_xy * J_xy_p - J_uv_p).norm(), 1e-10 * J_uv_p.norm()) << p.transpose();
  }
}

INSTANTIATE_TEST_SUITE_P(AllModels, CameraJacobian, ::testing::ValuesIn(test::all_test_intrinsics()),
                         [](const auto& info) { return info.param.name; });

TEST(CameraJacobianKannalaBrandt, BehindTheCameraMatchesCentralDifferences) {
  const Camera camera = test::make_camera(test::tumvi_cam0_kb());
  const auto project = [&camera](const Vec3& p) {
    Vec2 uv;
    EXPECT_TRUE(camera.project(p, &uv)) << p.transpose();
    return uv;
  };
  for (double theta_deg : {90.0, 95.0, 100.0, 110.0}) {
    for (double azimuth : {0.3, 2.0, 4.5}) {
      const double theta = theta_deg * std::numbers::pi / 180.0;
      const Vec3 p = 3.0 * Vec3(std::sin(theta) * std::cos(azimuth), std::sin(theta) * std::sin(azimuth),
                                std::cos(theta));
      Vec2 uv;
      Mat23 J_uv_p;
      ASSERT_TRUE(camera.project(p, &uv, &J_uv_p)) << p.transpose();
      const Mat23 J_numeric = numeric_jacobian<2, 3>(project, p, kRelativeStep * p.norm());
      EXPECT_LE((J_uv_p - J_numeric).norm(), kRelativeTol * J_uv_p.norm()) << "theta " << theta_deg;
    }
  }
}

}  // namespace
}  // namespace uno
