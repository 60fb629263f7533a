// The self-supervised loss of a frame triplet (t-1, t, t+1), no ground
// truth anywhere:
//
// - photometric: 0.85 * (1 - SSIM)/2 + 0.15 * L1 (torch_losses.hpp, the
//   back-end's definition) between the target and each source inverse-warped
//   into it; per pixel the minimum over the two sources (occlusion), and
//   auto-masking of static pixels as in monodepth2 (Godard et al. 2019): the
//   unwarped sources' errors join the minimum, so a pixel that looks the
//   same without any motion (a static camera, an object moving with it)
//   contributes no gradient. Warped pixels whose projection is invalid
//   (behind the camera, outside the model's domain or the source image)
//   take no part in the minimum. No random tie-breaking noise.
// - geometric consistency (SC-SfMLearner, Bian et al. 2019), weight 0.1:
//   |D_t->s - D_s| / (D_t->s + D_s) between the target's depth carried into
//   each source and the source's own predicted depth there, averaged over
//   the pixels that are valid and not auto-masked.
// - edge-aware smoothness of the mean-normalised target disparity (weight
//   1e-3, monodepth2's).
#pragma once

#include <array>

#include <torch/torch.h>

#include "train/torch_camera.hpp"
#include "train/view_synthesis.hpp"

namespace uno::train {

inline constexpr int kSourceFrames = 2;  // t-1 and t+1

struct LossWeights {
  double geometric = 0.1;
  double smoothness = 1e-3;
};

struct TripletPrediction {
  torch::Tensor target_image;  // [B, 1, H, W] in [0, 1]
  torch::Tensor target_depth;  // [B, 1, H, W] > 0
  torch::Tensor target_disparity;
  std::array<torch::Tensor, kSourceFrames> source_images;
  std::array<torch::Tensor, kSourceFrames> source_depths;
  std::array<RigidTransform, kSourceFrames> T_source_target;
  torch::Tensor direction_norm;  // the pose experts' direction_norm_penalty (the trainer adds it, weighted)
};

struct LossTerms {
  torch::Tensor total;
  torch::Tensor photometric;
  torch::Tensor geometric;
  torch::Tensor smoothness;
  torch::Tensor auto_masked_share;  // of the target's pixels (diagnostic, no gradient)
  torch::Tensor balance;            // MoE only (trainer.cpp): the load-balancing term, undefined otherwise
  // Per source, [B] (no gradient): the mean over the target's pixels of how
  // much the warped source explains better than the unwarped one,
  // mean(identity - min(warped, identity)) >= 0. What the graph's keep earns.
  std::array<torch::Tensor, kSourceFrames> warp_gain;
};

LossTerms self_supervised_loss(const TripletPrediction& p, const TorchCamera& camera, const CameraPoints& rays,
                               const LossWeights& weights);

}  // namespace uno::train
