// The UNO losses on torch tensors, for training: the same definitions as
// src/loss (one set of constants, included from there), written with
// torch's differentiable operations. tests/train checks them against
// src/loss pixel for pixel to float tolerance.
#pragma once

#include <torch/torch.h>

namespace uno::train {

// Per-pixel SSIM on 3x3 windows of reflection-padded images; x, y are
// [B, C, H, W] intensities in [0, 1].
torch::Tensor ssim_map(const torch::Tensor& x, const torch::Tensor& y);

// 0.85 * clamp((1 - SSIM) / 2, 0, 1) + 0.15 * |x - y|, per pixel and
// channel, as src/loss/photometric_map.hpp.
torch::Tensor photometric_error_map(const torch::Tensor& x, const torch::Tensor& y);

// |D_warped - D_target| / (D_warped + D_target), elementwise; depths > 0.
torch::Tensor geometric_error_map(const torch::Tensor& depth_warped, const torch::Tensor& depth_target);

// Edge-aware smoothness of a mean-normalised disparity (Godard et al.):
// |d_x disp| e^{-|d_x I|} + |d_y disp| e^{-|d_y I|}, averaged; disp and
// image are [B, 1, H, W].
torch::Tensor edge_aware_smoothness(const torch::Tensor& disparity, const torch::Tensor& image);

}  // namespace uno::train
