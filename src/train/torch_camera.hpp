// TorchCamera: uno's camera models (pinhole, radtan, equidistant /
// Kannala-Brandt; src/camera) on torch tensors, for the view synthesis of
// training. Same conventions as uno::Camera (pixel centres at integer
// coordinates, z forward) and the same valid domains (the models' own fold
// radius / angle from src/camera); tests/train checks project and
// unproject against uno::Camera to float tolerance on random points.
//
// project() is differentiable (it carries the gradient from the predicted
// depth and pose to the pixel coordinates); unproject() runs once per
// camera for the pixel grid, in double, by a fixed number of Newton steps.
#pragma once

#include <torch/torch.h>

#include "nn/networks/input_geometry.hpp"
#include "uno/camera/camera.hpp"

namespace uno::train {

struct CameraPoints {
  torch::Tensor values;  // [B, 2, N] pixels (project) or [B, 3, N] rays on the plane z = 1 (unproject)
  torch::Tensor valid;   // [B, 1, N] bool: in the model's domain (in front, before the fold)
};

class TorchCamera {
 public:
  // `intrinsics` as validated by uno::Camera::create.
  explicit TorchCamera(const CameraIntrinsics& intrinsics);

  const CameraIntrinsics& intrinsics() const { return k_; }

  // p_cam [B, 3, N] (any float dtype) -> pixels [B, 2, N].
  CameraPoints project(const torch::Tensor& p_cam) const;
  // Pixels [B, 2, N] -> the rays' points on the plane z = 1 (float64 inside,
  // returned in uv's dtype). Rays at or beyond 90 degrees are invalid.
  CameraPoints unproject(const torch::Tensor& uv) const;
  // unproject() of every pixel centre, row-major: [1, 3, H * W] float32.
  CameraPoints pixel_rays() const;

 private:
  torch::Tensor distort_plane(const torch::Tensor& x, const torch::Tensor& y, torch::Tensor* valid) const;
  torch::Tensor undistort_radtan(const torch::Tensor& xd, const torch::Tensor& yd, torch::Tensor* valid) const;
  torch::Tensor undistort_kannala_brandt(const torch::Tensor& xd, const torch::Tensor& yd, torch::Tensor* valid) const;

  CameraIntrinsics k_;
  double max_valid_radius_ = 0;  // as uno::Camera: |xy| for radtan, theta (rad) for Kannala-Brandt
};

// The camera of a network input (integer area factor and centred crop,
// src/nn/networks/input_geometry.hpp, the runtime's own map): focal lengths
// and principal point follow the pixel grid; distortion acts on normalised
// coordinates and does not change.
CameraIntrinsics network_input_intrinsics(const CameraIntrinsics& frame, const nn::networks::InputGeometry& g);

}  // namespace uno::train
