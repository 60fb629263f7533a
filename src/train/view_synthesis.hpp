// View synthesis for self-supervised training: a source frame inverse-warped
// into the target with the target's predicted depth, the relative pose and
// the runtime's own camera model (torch_camera.hpp).
//
// Sampling: bilinear (grid_sample, align_corners = true, so pixel centres
// sit at integer coordinates as in uno::Camera), padding "border": a
// projection outside the source image reads the nearest edge pixel, and is
// flagged invalid so that the loss can leave it out.
#pragma once

#include <torch/torch.h>

#include "train/torch_camera.hpp"

namespace uno::train {

// p_a = R p_b + t for a batch: R [B, 3, 3], t [B, 3, 1].
struct RigidTransform {
  torch::Tensor R;
  torch::Tensor t;

  RigidTransform inverse() const;
};

// Rodrigues' formula for axis-angle vectors [B, 3] (rad); smooth at zero.
torch::Tensor rotation_from_axis_angle(const torch::Tensor& axis_angle);

// A learned pose expert's 7 outputs [B, 7] (src/nn/networks/pose_expert.hpp:
// axis-angle, translation direction, log scale) as T_older_newer: the newer
// frame's pose in the older frame's camera, t = exp(log s) * t_dir / |t_dir|.
RigidTransform transform_from_expert_outputs(const torch::Tensor& outputs);
// log s of each row ([N, 1]) under the output convention (nn/networks/pose_expert.hpp).
torch::Tensor expert_log_scale(const torch::Tensor& outputs);
// Holds the raw direction's norm near kPoseDirectionNorm: the warp sees only
// the direction, and a norm that drifts small would lose it to int8 rounding.
torch::Tensor direction_norm_penalty(const torch::Tensor& outputs);

struct WarpedView {
  torch::Tensor image;            // [B, 1, H, W] the source sampled where the target's pixels project
  torch::Tensor valid;            // [B, 1, H, W] float 0/1: ray, projection and pixel inside the source image
  torch::Tensor projected_depth;  // [B, 1, H, W] z of the target's points in the source camera
  torch::Tensor sampled_depth;    // [B, 1, H, W] the source's own depth there
};

// target_depth, source_depth, source_image: [B, 1, H, W]; rays: the
// camera's pixel_rays() at H x W.
WarpedView inverse_warp(const torch::Tensor& source_image, const torch::Tensor& source_depth,
                        const torch::Tensor& target_depth, const RigidTransform& T_source_target,
                        const TorchCamera& camera, const CameraPoints& rays);

}  // namespace uno::train
