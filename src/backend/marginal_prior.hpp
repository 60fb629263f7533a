// The information a departed keyframe leaves on the keyframes that stay:
// the Schur complement of its pose (and of the inverse depths of the
// landmarks it hosted) in the Gauss-Newton system of its factors, taken at
// the estimate the window had when it left (the linearisation point).
//
// As a cost term of the next solves (same convention as the adjuster's:
// squared residuals summed, no 1/2), with delta_k = log(T_k T_lin_k^-1),
// the left perturbation that takes block k from its linearisation point:
//   E(delta) = 2 b^T delta + delta^T H delta.
// H is symmetric positive semi-definite; its null space holds the gauge
// (the monocular window's pose and scale), which the window fixes itself.
#pragma once

#include <array>
#include <cstdint>

#include <Eigen/Core>

#include "backend/window_capacity.hpp"
#include "uno/se3.hpp"

namespace uno {

// A prior spans the keyframes that stay when the oldest leaves.
constexpr int kMaxPriorBlocks = kMaxWindowKeyframes - 1;
constexpr int kMaxPriorDof = kMaxPriorBlocks * kPoseDof;

struct MarginalPrior {
  using Matrix = Eigen::Matrix<double, kMaxPriorDof, kMaxPriorDof>;
  using Vector = Eigen::Matrix<double, kMaxPriorDof, 1>;

  int num_blocks = 0;  // 0: no prior
  // Keyframe of each block in the problem it is attached to.
  std::array<int, kMaxPriorBlocks> keyframe{};
  // The owner's identity of each block's keyframe (e.g. its frame index),
  // kept so that the prior can follow the keyframes when the window slides.
  std::array<std::uint64_t, kMaxPriorBlocks> frame_index{};
  std::array<SE3, kMaxPriorBlocks> T_cam_world_lin{};
  Matrix H = Matrix::Zero();  // top-left 6 num_blocks square used
  Vector b = Vector::Zero();

  int dof() const { return num_blocks * kPoseDof; }
};

}  // namespace uno
