// The warp's geometry on a rendered pair with the renderer's exact depth
// and poses (test-only knowledge): the source warped into the target must
// match the target far better than the unwarped source, so the pose
// convention, the camera model and the sampling grid all agree. And the
// expert-output parametrisation and Rodrigues' formula against uno's SE3.
#include <gtest/gtest.h>
#include <torch/torch.h>

#include "nn/networks/pose_expert.hpp"
#include "train/torch_losses.hpp"
#include "train/view_synthesis.hpp"
#include "uno/se3.hpp"
#include "uno/tools/synthetic.hpp"

namespace uno::train {
namespace {

torch::Tensor image_tensor(const ImageView& v) {
  auto t = torch::empty({1, 1, v.height, v.width});
  auto a = t.accessor<float, 4>();
  for (int y = 0; y < v.height; ++y) {
    for (int x = 0; x < v.width; ++x) a[0][0][y][x] = v.at(x, y) / 255.0f;
  }
  return t;
}

RigidTransform to_torch(const SE3& T) {
  auto R = torch::empty({1, 3, 3});
  auto t = torch::empty({1, 3, 1});
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) R[0][r][c] = T.rotation()(r, c);
    t[0][r][0] = T.translation()(r);
  }
  return {R, t};
}

TEST(ViewSynthesis, ExactDepthAndPoseWarpTheSourceOntoTheTarget) {
  SyntheticConfig config;
  config.profile = MotionProfile::kDrone;
  config.frames = 4;
  config.width = 160;
  config.height = 120;
  config.render_depth = true;
  auto seq = SyntheticSequence::create(config).value();
  const auto source = image_tensor(seq->render_frame(2).value().image);
  const auto target_frame = seq->render_frame(1).value();
  const auto target = image_tensor(target_frame.image);
  auto depth = torch::from_blob(const_cast<float*>(seq->depth_m().data()), {1, 1, 120, 160}).clone();
  depth = torch::where(depth > 0, depth, torch::full_like(depth, 1e3));  // sky: far away
  const SE3 T_source_target = seq->groundtruth()[2].T_world_cam.inverse() * seq->groundtruth()[1].T_world_cam;
  const TorchCamera camera(seq->camera().intrinsics());
  const auto view = inverse_warp(source, depth, depth, to_torch(T_source_target), camera, camera.pixel_rays());
  const auto valid = view.valid > 0;
  ASSERT_GT(valid.to(torch::kFloat32).mean().item<double>(), 0.5);
  const double warped = photometric_error_map(view.image, target).masked_select(valid).mean().item<double>();
  const double unwarped = photometric_error_map(source, target).masked_select(valid).mean().item<double>();
  std::printf("photometric error: unwarped %.4f, warped with exact depth and pose %.4f\n", unwarped, warped);
  EXPECT_LT(warped, 0.5 * unwarped);
  // The wrong direction must be visibly worse: the convention is tested, not assumed.
  const auto wrong = inverse_warp(source, depth, depth, to_torch(T_source_target.inverse()), camera,
                                  camera.pixel_rays());
  const double inverted = photometric_error_map(wrong.image, target).masked_select(valid).mean().item<double>();
  EXPECT_GT(inverted, 1.5 * warped);
}

// The gradient reaches the pose: from a wrong translation, gradient steps on
// the photometric error alone move the pose towards the true one.
TEST(ViewSynthesis, PhotometricGradientCorrectsAWrongTranslation) {
  SyntheticConfig config;
  config.profile = MotionProfile::kCar;
  config.frames = 3;
  config.width = 160;
  config.height = 120;
  config.render_depth = true;
  auto seq = SyntheticSequence::create(config).value();
  const auto source = image_tensor(seq->render_frame(1).value().image);
  const auto target = image_tensor(seq->render_frame(0).value().image);
  auto depth = torch::from_blob(const_cast<float*>(seq->depth_m().data()), {1, 1, 120, 160}).clone();
  depth = torch::where(depth > 0, depth, torch::full_like(depth, 1e3));
  const SE3 truth = seq->groundtruth()[1].T_world_cam.inverse() * seq->groundtruth()[0].T_world_cam;
  const RigidTransform exact = to_torch(truth);
  auto t = (exact.t * 0.5).clone().requires_grad_(true);
  const TorchCamera camera(seq->camera().intrinsics());
  const auto rays = camera.pixel_rays();
  torch::optim::Adam adam({t}, torch::optim::AdamOptions(0.02));
  const double start = (t - exact.t).norm().item<double>();
  for (int i = 0; i < 60; ++i) {
    adam.zero_grad();
    const auto view = inverse_warp(source, depth, depth, {exact.R, t}, camera, rays);
    (photometric_error_map(view.image, target) * view.valid).mean().backward();
    adam.step();
  }
  const double end = (t - exact.t).norm().item<double>();
  std::printf("translation error %.3f m -> %.3f m (|t| = %.3f m)\n", start, end, exact.t.norm().item<double>());
  EXPECT_LT(end, 0.5 * start);
}

TEST(ViewSynthesis, RodriguesAndExpertOutputsMatchUnoSE3) {
  const Vec3 phi(0.3, -0.2, 0.5);
  const Mat3 R = so3_exp(phi);
  const auto ours = rotation_from_axis_angle(torch::tensor({{0.3, -0.2, 0.5}}, torch::kFloat64));
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(ours[0][r][c].item<double>(), R(r, c), 1e-12);
  }
  // Zero rotation: identity, finite gradient.
  auto zero = torch::zeros({1, 3}, torch::TensorOptions().dtype(torch::kFloat64).requires_grad(true));
  rotation_from_axis_angle(zero).sum().backward();
  EXPECT_TRUE(torch::isfinite(zero.grad()).all().item<bool>());
  // 7 raw outputs under the convention (nn/networks/pose_expert.hpp): axis-angle in 0.01 rad, a
  // direction of any length, log s relative to log 0.01; the same decode as the runtime's.
  const double raw_log_s = std::log(2.0) - nn::networks::kPoseLogScaleOffset;
  const auto T = transform_from_expert_outputs(torch::tensor({{0.0, 50.0, 0.0, 3.0, 0.0, 4.0, raw_log_s}}));
  EXPECT_NEAR(T.t[0][0][0].item<double>(), 2.0 * 0.6, 1e-6);
  EXPECT_NEAR(T.t[0][2][0].item<double>(), 2.0 * 0.8, 1e-6);
  const Mat3 R_half = so3_exp(Vec3(0.0, 0.5, 0.0));
  for (int r = 0; r < 3; ++r) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(T.R[0][r][c].item<double>(), R_half(r, c), 1e-6);
  }
}

}  // namespace
}  // namespace uno::train
