// project/unproject and distort/undistort are inverses of each other over
// the whole image, for every model.
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "core/prng.hpp"
#include "test_cameras.hpp"
#include "uno/camera/camera.hpp"

namespace uno {
namespace {

constexpr int kGridStepPx = 8;
constexpr double kPixelTol = 1e-9;
constexpr double kPlaneTol = 1e-12;
constexpr double kBearingTol = 1e-12;
constexpr std::uint64_t kSeed = 20240611;

class CameraRoundTrip : public ::testing::TestWithParam<test::NamedIntrinsics> {
 protected:
  Camera camera_ = test::make_camera(GetParam().intrinsics);
};

TEST_P(CameraRoundTrip, UnprojectThenProjectReturnsEveryPixel) {
  int checked = 0;
  for (const Vec2& uv : test::pixel_grid(camera_, kGridStepPx)) {
    Vec3 bearing;
    ASSERT_TRUE(camera_.unproject(uv, &bearing)) << "uv " << uv.transpose();
    EXPECT_NEAR(bearing.norm(), 1.0, 1e-15);
    Vec2 uv_back;
    ASSERT_TRUE(camera_.project(bearing, &uv_back)) << "uv " << uv.transpose();
    EXPECT_LT((uv_back - uv).norm(), kPixelTol) << "uv " << uv.transpose();
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

TEST_P(CameraRoundTrip, UndistortThenDistortReturnsEveryPixel) {
  for (const Vec2& uv : test::pixel_grid(camera_, kGridStepPx)) {
    Vec3 bearing;
    ASSERT_TRUE(camera_.unproject(uv, &bearing));
    Vec2 xy;
    const bool undistorted = camera_.undistort(uv, &xy);
    // Only rays in front of the camera have a point on the plane z = 1.
    ASSERT_EQ(undistorted, bearing.z() > 0.0) << "uv " << uv.transpose();
    if (!undistorted) continue;
    EXPECT_LT((Vec3(xy.x(), xy.y(), 1.0).normalized() - bearing).norm(), kBearingTol);
    Vec2 uv_back;
    ASSERT_TRUE(camera_.distort(xy, &uv_back)) << "uv " << uv.transpose();
    EXPECT_LT((uv_back - uv).norm(), kPixelTol) << "uv " << uv.transpose();
  }
}

TEST_P(CameraRoundTrip, DistortThenUndistortReturnsEveryPlanePoint) {
  // The image-plane points an ideal pinhole with the same K would see over
  // the image; distortion moves them, but they stay in the model's domain.
  const Camera& c = camera_;
  const CameraIntrinsics& k = c.intrinsics();
  for (const Vec2& grid_uv : test::pixel_grid(c, kGridStepPx)) {
    const Vec2 xy((grid_uv.x() - k.cx) / k.fx, (grid_uv.y() - k.cy) / k.fy);
    Vec2 uv;
    ASSERT_TRUE(c.distort(xy, &uv)) << "xy " << xy.transpose();
    Vec2 xy_back;
    ASSERT_TRUE(c.undistort(uv, &xy_back)) << "xy " << xy.transpose();
    EXPECT_LT((xy_back - xy).norm(), kPlaneTol) << "xy " << xy.transpose();
  }
}

TEST_P(CameraRoundTrip, ProjectThenUnprojectReturnsTheBearing) {
  Prng prng(kSeed);
  for (const Vec2& uv : test::pixel_grid(camera_, 4 * kGridStepPx)) {
    Vec3 bearing;
    ASSERT_TRUE(camera_.unproject(uv, &bearing));
    // Any depth along the ray: projection is scale-free.
    const double depth_m = 0.1 + 100.0 * prng.uniform01();
    Vec2 uv_projected;
    ASSERT_TRUE(camera_.project(depth_m * bearing, &uv_projected));
    EXPECT_LT((uv_projected - uv).norm(), kPixelTol);
    Vec3 bearing_back;
    ASSERT_TRUE(camera_.unproject(uv_projected, &bearing_back));
    EXPECT_LT((bearing_back - bearing).norm(), kBearingTol);
  }
}

TEST_P(CameraRoundTrip, OpticalAxisMapsToThePrincipalPoint) {
  Vec2 uv;
  ASSERT_TRUE(camera_.project(Vec3(0.0, 0.0, 3.0), &uv));
  const CameraIntrinsics& k = camera_.intrinsics();
  EXPECT_NEAR(uv.x(), k.cx, 1e-12);
  EXPECT_NEAR(uv.y(), k.cy, 1e-12);
  Vec3 bearing;
  ASSERT_TRUE(camera_.unproject(Vec2(k.cx, k.cy), &bearing));
  EXPECT_LT((bearing - Vec3::UnitZ()).norm(), 1e-15);
}

INSTANTIATE_TEST_SUITE_P(AllModels, CameraRoundTrip, ::testing::ValuesIn(test::all_test_intrinsics()),
                         [](const auto& info) { return info.param.name; });

TEST(CameraRoundTripKannalaBrandt, RaysBeyondNinetyDegrees) {
  const Camera camera = test::make_camera(test::tumvi_cam0_kb());
  constexpr double kThetaRad = 100.0 * std::numbers::pi / 180.0;
  constexpr int kAzimuths = 12;
  for (int i = 0; i < kAzimuths; ++i) {
    const double azimuth = 2.0 * std::numbers::pi * i / kAzimuths;
    const Vec3 bearing(std::sin(kThetaRad) * std::cos(azimuth), std::sin(kThetaRad) * std::sin(azimuth),
                       std::cos(kThetaRad));
    ASSERT_LT(bearing.z(), 0.0);
    Vec2 uv;
    ASSERT_TRUE(camera.project(2.5 * bearing, &uv)) << "azimuth " << azimuth;
    // Farther from the principal point than the 90 degree circle.
    Vec2 uv_90;
    ASSERT_TRUE(camera.project(Vec3(std::cos(azimuth), std::sin(azimuth), 0.0), &uv_90));
    const Vec2 centre(camera.intrinsics().cx, camera.intrinsics().cy);
    EXPECT_GT((uv - centre).norm(), (uv_90 - centre).norm());
    Vec3 bearing_back;
    ASSERT_TRUE(camera.unproject(uv, &bearing_back));
    EXPECT_LT((bearing_back - bearing).norm(), kBearingTol);
    EXPECT_NEAR(std::acos(bearing_back.z()), kThetaRad, 1e-12);
    // Not representable on the plane z = 1.
    Vec2 xy;
    EXPECT_FALSE(camera.undistort(uv, &xy));
  }
}

TEST(CameraRoundTripKannalaBrandt, ImageCornersLookBeyondNinetyDegrees) {
  const Camera camera = test::make_camera(test::tumvi_cam0_kb());
  Vec3 bearing;
  ASSERT_TRUE(camera.unproject(Vec2(0.0, 0.0), &bearing));
  EXPECT_GT(std::acos(bearing.z()) * 180.0 / std::numbers::pi, 110.0);
}

TEST(CameraRoundTripEuroc, EveryBorderPixelUndistortsAndRoundTrips) {
  const Camera camera = test::make_camera(test::euroc_cam0_radtan());
  std::vector<Vec2> border;
  for (int u = 0; u < camera.width(); ++u) {
    border.emplace_back(u, 0.0);
    border.emplace_back(u, camera.height() - 1.0);
  }
  for (int v = 0; v < camera.height(); ++v) {
    border.emplace_back(0.0, v);
    border.emplace_back(camera.width() - 1.0, v);
  }
  double worst_px = 0.0;
  for (const Vec2& uv : border) {
    Vec2 xy;
    ASSERT_TRUE(camera.undistort(uv, &xy)) << "uv " << uv.transpose();
    Vec2 uv_back;
    ASSERT_TRUE(camera.distort(xy, &uv_back)) << "uv " << uv.transpose();
    worst_px = std::max(worst_px, (uv_back - uv).norm());
    Vec3 bearing;
    ASSERT_TRUE(camera.unproject(uv, &bearing));
    ASSERT_TRUE(camera.project(bearing, &uv_back));
    worst_px = std::max(worst_px, (uv_back - uv).norm());
  }
  EXPECT_LT(worst_px, kPixelTol);
  // The barrel distortion pushes the corners well out on the plane.
  Vec2 corner_xy;
  ASSERT_TRUE(camera.undistort(Vec2(0.0, 0.0), &corner_xy));
  EXPECT_GT(corner_xy.norm(), 1.05 * Vec2(367.215 / 458.654, 248.375 / 457.296).norm());
}

}  // namespace
}  // namespace uno
