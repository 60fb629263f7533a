// The trainer's camera models against uno::Camera: project and unproject of
// random points for pinhole, radtan and equidistant (Kannala-Brandt), the
// pixels to float tolerance and the valid flags identical.
#include <cmath>

#include <gtest/gtest.h>
#include <torch/torch.h>

#include "train/torch_camera.hpp"
#include "uno/camera/camera.hpp"

namespace uno::train {
namespace {

constexpr int kPoints = 2000;

CameraIntrinsics base(CameraModelType type) {
  CameraIntrinsics k;
  k.type = type;
  k.fx = 458.654;
  k.fy = 457.296;
  k.cx = 367.215;
  k.cy = 248.375;
  k.width = 752;
  k.height = 480;
  return k;
}

std::vector<CameraIntrinsics> models() {
  auto pinhole = base(CameraModelType::kPinhole);
  auto radtan = base(CameraModelType::kRadTan);  // EuRoC cam0
  radtan.dist = {-0.28340811, 0.07395907, 0.00019359, 1.76187114e-05, 0.0};
  auto strong = base(CameraModelType::kRadTan);  // with k3, folds inside the image's corners
  strong.dist = {-0.35, 0.12, -0.001, 0.002, -0.02};
  auto fisheye = base(CameraModelType::kKannalaBrandt);  // TUM VI-like
  fisheye.fx = fisheye.fy = 190.97;
  fisheye.dist = {0.0034823894, 0.0007150348, -0.0020532361, 0.0002029367, 0.0};
  return {pinhole, radtan, strong, fisheye};
}

TEST(TorchCamera, ProjectMatchesUnoCameraOnRandomPoints) {
  torch::manual_seed(3);
  for (const CameraIntrinsics& k : models()) {
    const Camera camera = Camera::create(k).value();
    const TorchCamera tc(k);
    // Mostly in front, some behind and some far off axis (outside the domain).
    auto p = torch::randn({1, 3, kPoints}, torch::kFloat64) * 1.5;
    p.select(1, 2) += 3.0;
    const auto got = tc.project(p.to(torch::kFloat32));
    int agree = 0, valid = 0;
    for (int i = 0; i < kPoints; ++i) {
      const Vec3 pc(p[0][0][i].item<double>(), p[0][1][i].item<double>(), p[0][2][i].item<double>());
      Vec2 uv;
      const bool ok = camera.project(pc, &uv);
      const bool ours = got.valid[0][0][i].item<bool>();
      agree += ok == ours;
      if (!ok || !ours) continue;
      ++valid;
      const double du = got.values[0][0][i].item<double>() - uv.x();
      const double dv = got.values[0][1][i].item<double>() - uv.y();
      // float32 pixels: ~1e-7 relative of coordinates up to a few thousand px.
      ASSERT_LT(std::hypot(du, dv), 1e-3 * (1.0 + uv.norm() / 1000.0)) << to_string(k.type) << " point " << i;
    }
    EXPECT_EQ(agree, kPoints) << to_string(k.type);
    EXPECT_GT(valid, kPoints / 2) << to_string(k.type);
  }
}

TEST(TorchCamera, UnprojectMatchesUnoCameraOnRandomPixels) {
  torch::manual_seed(4);
  for (const CameraIntrinsics& k : models()) {
    const Camera camera = Camera::create(k).value();
    const TorchCamera tc(k);
    auto uv = torch::rand({1, 2, kPoints}, torch::kFloat64);
    uv.select(1, 0) *= k.width;
    uv.select(1, 1) *= k.height;
    const auto got = tc.unproject(uv);
    int valid = 0;
    for (int i = 0; i < kPoints; ++i) {
      Vec3 bearing;
      const Vec2 px(uv[0][0][i].item<double>(), uv[0][1][i].item<double>());
      // Rays on the plane z = 1 exist up to 90 degrees only.
      const bool ok = camera.unproject(px, &bearing) && bearing.z() > 0.0;
      ASSERT_EQ(ok, got.valid[0][0][i].item<bool>()) << to_string(k.type) << " pixel " << px.transpose();
      if (!ok) continue;
      ++valid;
      const Vec3 ray(got.values[0][0][i].item<double>(), got.values[0][1][i].item<double>(), 1.0);
      ASSERT_LT((ray.normalized() - bearing).norm(), 1e-9) << to_string(k.type);
    }
    EXPECT_GT(valid, kPoints / 2) << to_string(k.type);
  }
}

TEST(TorchCamera, PixelRaysProjectBackToTheirPixels) {
  for (const CameraIntrinsics& k0 : models()) {
    const CameraIntrinsics k = network_input_intrinsics(k0, nn::networks::choose_input_geometry(k0.width, k0.height,
                                                                                                94 * 60, 8));
    const TorchCamera tc(k);
    const auto rays = tc.pixel_rays();
    const auto back = tc.project(rays.values * 3.0f);
    const auto v = torch::arange(k.height).view({-1, 1}).expand({k.height, k.width}).reshape(-1);
    const auto u = torch::arange(k.width).view({1, -1}).expand({k.height, k.width}).reshape(-1);
    const auto valid = (rays.valid & back.valid).squeeze();
    EXPECT_GT(valid.sum().item<int>(), k.width * k.height / 2);
    const auto err = (back.values[0][0] - u).abs().masked_select(valid).max().item<double>() +
                     (back.values[0][1] - v).abs().masked_select(valid).max().item<double>();
    EXPECT_LT(err, 1e-3) << to_string(k.type);
  }
}

TEST(TorchCamera, ResampledIntrinsicsKeepPixelCentres) {
  CameraIntrinsics k = base(CameraModelType::kPinhole);
  k.width = 640;
  k.height = 480;
  k.cx = 319.5;
  k.cy = 239.5;
  const auto g = nn::networks::choose_input_geometry(640, 480, 320 * 240, 8);
  ASSERT_EQ(g.factor, 2);
  const auto half = network_input_intrinsics(k, g);
  EXPECT_DOUBLE_EQ(half.cx, 159.5);
  EXPECT_DOUBLE_EQ(half.cy, 119.5);
  EXPECT_DOUBLE_EQ(half.fx, k.fx / 2);
}

}  // namespace
}  // namespace uno::train
