#include "train/torch_losses.hpp"

#include "loss/geometric_error.hpp"
#include "loss/photometric_error.hpp"
#include "loss/ssim.hpp"

namespace uno::train {
namespace F = torch::nn::functional;

namespace {

torch::Tensor box_3x3(const torch::Tensor& x) {
  const auto padded = F::pad(x, F::PadFuncOptions({1, 1, 1, 1}).mode(torch::kReflect));
  return F::avg_pool2d(padded, F::AvgPool2dFuncOptions(3).stride(1));
}

}  // namespace

torch::Tensor ssim_map(const torch::Tensor& x, const torch::Tensor& y) {
  const auto mu_x = box_3x3(x);
  const auto mu_y = box_3x3(y);
  // E[x^2] - E[x]^2: the usual training form. src/loss centres the sums
  // instead; on [0, 1] images the two agree to float rounding (tested).
  const auto var_x = box_3x3(x * x) - mu_x * mu_x;
  const auto var_y = box_3x3(y * y) - mu_y * mu_y;
  const auto cov_xy = box_3x3(x * y) - mu_x * mu_y;
  const double c1 = loss::kSsimC1;
  const double c2 = loss::kSsimC2;
  const auto numerator = (2 * mu_x * mu_y + c1) * (2 * cov_xy + c2);
  const auto denominator = (mu_x * mu_x + mu_y * mu_y + c1) * (var_x + var_y + c2);
  return numerator / denominator;
}

torch::Tensor photometric_error_map(const torch::Tensor& x, const torch::Tensor& y) {
  const auto dissimilarity = torch::clamp((1 - ssim_map(x, y)) / 2, 0, 1);
  return loss::kSsimShare * dissimilarity + loss::kL1Share * (x - y).abs();
}

torch::Tensor geometric_error_map(const torch::Tensor& depth_warped, const torch::Tensor& depth_target) {
  return (depth_warped - depth_target).abs() / (depth_warped + depth_target);
}

torch::Tensor edge_aware_smoothness(const torch::Tensor& disparity, const torch::Tensor& image) {
  using torch::indexing::None;
  using torch::indexing::Slice;
  // Normalised by the mean so that the term does not push the scale of a
  // depth that has none (monocular) towards zero.
  const auto disp = disparity / (disparity.mean({2, 3}, true) + 1e-7);
  const auto grad_disp_x = (disp.index({Slice(), Slice(), Slice(), Slice(None, -1)}) -
                            disp.index({Slice(), Slice(), Slice(), Slice(1, None)}))
                               .abs();
  const auto grad_disp_y =
      (disp.index({Slice(), Slice(), Slice(None, -1)}) - disp.index({Slice(), Slice(), Slice(1, None)})).abs();
  const auto grad_img_x = (image.index({Slice(), Slice(), Slice(), Slice(None, -1)}) -
                           image.index({Slice(), Slice(), Slice(), Slice(1, None)}))
                              .abs();
  const auto grad_img_y =
      (image.index({Slice(), Slice(), Slice(None, -1)}) - image.index({Slice(), Slice(), Slice(1, None)})).abs();
  return (grad_disp_x * torch::exp(-grad_img_x)).mean() + (grad_disp_y * torch::exp(-grad_img_y)).mean();
}

}  // namespace uno::train
