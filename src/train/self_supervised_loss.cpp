#include "train/self_supervised_loss.hpp"

#include "train/torch_losses.hpp"

namespace uno::train {
namespace {

// Above any photometric error (at most 1): an invalid warp never wins the minimum.
constexpr double kInvalidError = 10.0;
// Keeps the geometric error finite where a masked-out point lands behind the camera.
constexpr double kMinProjectedDepth = 1e-3;

}  // namespace

LossTerms self_supervised_loss(const TripletPrediction& p, const TorchCamera& camera, const CameraPoints& rays,
                               const LossWeights& weights) {
  std::vector<torch::Tensor> reprojection;
  std::vector<torch::Tensor> identity;
  std::vector<torch::Tensor> geometric;
  std::vector<torch::Tensor> valid;
  for (int s = 0; s < kSourceFrames; ++s) {
    const WarpedView view = inverse_warp(p.source_images[s], p.source_depths[s], p.target_depth, p.T_source_target[s],
                                         camera, rays);
    const auto error = photometric_error_map(view.image, p.target_image);
    reprojection.push_back(torch::where(view.valid > 0, error, torch::full_like(error, kInvalidError)));
    identity.push_back(photometric_error_map(p.source_images[s], p.target_image));
    geometric.push_back(
        geometric_error_map(torch::clamp_min(view.projected_depth, kMinProjectedDepth), view.sampled_depth));
    valid.push_back(view.valid);
  }
  const auto min_reprojection = std::get<0>(torch::stack(reprojection, 0).min(0));
  const auto min_identity = std::get<0>(torch::stack(identity, 0).min(0));
  const auto moving = (min_reprojection < min_identity).to(torch::kFloat32);

  LossTerms terms;
  terms.photometric = torch::minimum(min_reprojection, min_identity).mean();
  auto geo_sum = torch::zeros({}, p.target_depth.options());
  auto geo_count = torch::zeros({}, p.target_depth.options());
  for (int s = 0; s < kSourceFrames; ++s) {
    const auto mask = (valid[s] * moving).detach();
    geo_sum = geo_sum + (geometric[s] * mask).sum();
    geo_count = geo_count + mask.sum();
  }
  terms.geometric = geo_sum / torch::clamp_min(geo_count, 1.0);
  terms.smoothness = edge_aware_smoothness(p.target_disparity, p.target_image);
  terms.total = terms.photometric + weights.geometric * terms.geometric + weights.smoothness * terms.smoothness;
  terms.auto_masked_share = 1.0 - moving.mean();
  for (int s = 0; s < kSourceFrames; ++s) {
    const auto explained = torch::minimum(reprojection[s], identity[s]).detach();
    terms.warp_gain[s] = (identity[s].detach() - explained).mean({1, 2, 3});
  }
  return terms;
}

}  // namespace uno::train
