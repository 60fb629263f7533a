#include "train/view_synthesis.hpp"

#include "nn/networks/pose_expert.hpp"

namespace uno::train {
namespace F = torch::nn::functional;
using torch::indexing::Slice;

namespace {

// Keeps sqrt and the division differentiable at a zero vector.
constexpr double kTinyNorm2 = 1e-12;

torch::Tensor skew(const torch::Tensor& v) {
  const auto zero = torch::zeros_like(v.select(1, 0));
  const auto x = v.select(1, 0), y = v.select(1, 1), z = v.select(1, 2);
  return torch::stack({zero, -z, y, z, zero, -x, -y, x, zero}, 1).view({-1, 3, 3});
}

// Pixel coordinates -> grid_sample's [-1, 1] with align_corners = true.
torch::Tensor sampling_grid(const torch::Tensor& uv, std::int64_t height, std::int64_t width) {
  const auto gx = uv.select(1, 0) * (2.0 / static_cast<double>(width - 1)) - 1.0;
  const auto gy = uv.select(1, 1) * (2.0 / static_cast<double>(height - 1)) - 1.0;
  return torch::stack({gx, gy}, -1).view({uv.size(0), height, width, 2});
}

torch::Tensor sample(const torch::Tensor& image, const torch::Tensor& grid) {
  return F::grid_sample(
      image, grid, F::GridSampleFuncOptions().mode(torch::kBilinear).padding_mode(torch::kBorder).align_corners(true));
}

}  // namespace

RigidTransform RigidTransform::inverse() const {
  const auto Rt = R.transpose(1, 2);
  return {Rt, -torch::matmul(Rt, t)};
}

torch::Tensor rotation_from_axis_angle(const torch::Tensor& axis_angle) {
  const auto theta2 = (axis_angle * axis_angle).sum(1, true) + kTinyNorm2;
  const auto theta = torch::sqrt(theta2).unsqueeze(2);
  const auto K = skew(axis_angle);
  const auto eye = torch::eye(3, axis_angle.options()).unsqueeze(0);
  // sin(theta)/theta and (1 - cos(theta))/theta^2 applied to the unnormalised K.
  const auto a = torch::sin(theta) / theta;
  const auto b = (1 - torch::cos(theta)) / theta2.unsqueeze(2);
  return eye + a * K + b * torch::matmul(K, K);
}

RigidTransform transform_from_expert_outputs(const torch::Tensor& outputs) {
  using namespace nn::networks;
  const auto w = kPoseRotationUnitRad * outputs.index({Slice(), Slice(kPoseRotation, kPoseRotation + 3)});
  const auto dir = outputs.index({Slice(), Slice(kPoseTranslation, kPoseTranslation + 3)});
  const auto unit = dir / torch::sqrt((dir * dir).sum(1, true) + kTinyNorm2);
  return {rotation_from_axis_angle(w), (torch::exp(expert_log_scale(outputs)) * unit).unsqueeze(2)};
}

torch::Tensor expert_log_scale(const torch::Tensor& outputs) {
  using namespace nn::networks;
  return outputs.index({Slice(), Slice(kPoseLogScale, kPoseLogScale + 1)}) + kPoseLogScaleOffset;
}

torch::Tensor direction_norm_penalty(const torch::Tensor& outputs) {
  using namespace nn::networks;
  const auto dir = outputs.index({Slice(), Slice(kPoseTranslation, kPoseTranslation + 3)});
  const auto norm = torch::sqrt((dir * dir).sum(1) + kTinyNorm2);
  return ((norm - kPoseDirectionNorm) / kPoseDirectionNorm).square().mean();
}

WarpedView inverse_warp(const torch::Tensor& source_image, const torch::Tensor& source_depth,
                        const torch::Tensor& target_depth, const RigidTransform& T_source_target,
                        const TorchCamera& camera, const CameraPoints& rays) {
  const std::int64_t b = target_depth.size(0);
  const std::int64_t h = target_depth.size(2);
  const std::int64_t w = target_depth.size(3);
  const auto p_target = rays.values * target_depth.view({b, 1, h * w});
  const auto p_source = torch::matmul(T_source_target.R, p_target) + T_source_target.t;
  const auto projected = camera.project(p_source);
  const auto u = projected.values.select(1, 0);
  const auto v = projected.values.select(1, 1);
  const auto inside = (u >= 0) & (u <= w - 1) & (v >= 0) & (v <= h - 1);
  const auto valid = (projected.valid.squeeze(1) & rays.valid.squeeze(1) & inside).to(torch::kFloat32);
  // Invalid projections may be inf or nan: sample somewhere harmless instead.
  const auto uv = torch::where(projected.valid, projected.values, torch::zeros_like(projected.values));
  const auto grid = sampling_grid(uv, h, w);
  WarpedView view;
  view.image = sample(source_image, grid);
  view.valid = valid.view({b, 1, h, w});
  view.projected_depth = p_source.select(1, 2).view({b, 1, h, w});
  view.sampled_depth = sample(source_depth, grid);
  return view;
}

}  // namespace uno::train
