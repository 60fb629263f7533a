// Block arithmetic shared by the bundle adjuster's files (private to
// backend): index casts, camera centres and the writes into the upper
// triangle of the reduced camera system.
#pragma once

#include <cstddef>
#include <limits>

#include <Eigen/Core>

#include "pose/reprojection_jacobian.hpp"
#include "uno/se3.hpp"

namespace uno::bundle {

constexpr double kInfinity = std::numeric_limits<double>::infinity();

inline std::size_t at(int i) { return static_cast<std::size_t>(i); }

// Centre of a camera in the world: c = -R^T t.
inline Vec3 camera_centre(const SE3& T_cam_world) {
  return -(T_cam_world.rotation().transpose() * T_cam_world.translation());
}

// Adds the (rows x cols) block M at (ra, rb) to the upper triangle of the
// symmetric S (the mirrored block when ra > rb). Blocks of different
// keyframes never overlap partially: offsets are keyframe-aligned.
template <typename Matrix, typename Derived>
void add_upper(Matrix& S, int ra, int rb, const Eigen::MatrixBase<Derived>& M) {
  if (ra <= rb) {
    S.block(ra, rb, M.rows(), M.cols()) += M;
  } else {
    S.block(rb, ra, M.cols(), M.rows()) += M.transpose();
  }
}

// S(ra + i, rb + j) += sum_r A(r, i) * B(r, j) for 2x6 A, B: straight into
// S, no 6x6 temporary (this and the next are the inner loop of the solve).
template <typename Matrix>
void add_At_B(Matrix& S, int ra, int rb, const Mat26& A, const Mat26& B) {
  for (int j = 0; j < 6; ++j) {
    double* column = S.col(rb + j).data() + ra;
    const double b0 = B(0, j), b1 = B(1, j);
    for (int i = 0; i < 6; ++i) column[i] += A(0, i) * b0 + A(1, i) * b1;
  }
}

// The upper triangle of S(r.., r..) += A^T A (the lower one is never read).
template <typename Matrix>
void add_At_A_upper(Matrix& S, int r, const Mat26& A, const Mat26& wA) {
  for (int j = 0; j < 6; ++j) {
    double* column = S.col(r + j).data() + r;
    const double b0 = wA(0, j), b1 = wA(1, j);
    for (int i = 0; i <= j; ++i) column[i] += A(0, i) * b0 + A(1, i) * b1;
  }
}

}  // namespace uno::bundle
