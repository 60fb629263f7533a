// Decomposition of a plane-induced homography H = R + t n^T / d into its
// motion and plane (Faugeras & Lustman 1988, the SVD method).
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "uno/se3.hpp"

namespace uno {

struct PlanarMotion {
  Mat3 R_cur_ref = Mat3::Identity();
  Vec3 t_over_d = Vec3::Zero();  // t_cur_ref / d: translation in units of the plane distance
  Vec3 n_ref = Vec3::UnitZ();    // plane normal in the reference frame, n^T X_ref = d > 0
};

constexpr int kMaxPlanarMotions = 4;

struct PlanarMotions {
  std::array<PlanarMotion, kMaxPlanarMotions> motions;
  int count = 0;
  bool pure_rotation = false;  // singular values all equal: H is a rotation, t = 0, n undefined
};

// Scales H so that it equals R + t n^T / d exactly: middle singular value 1,
// and the sign that gives H x_ref a positive third coordinate (positive
// depth ratio) for most of the masked correspondences.
Mat3 normalise_homography(const Mat3& H, std::span<const Vec3> x_ref, std::span<const std::uint8_t> mask);

// H as returned by normalise_homography. Lists the factorisations
// R + t n^T = H (at most four); (t, n) and (-t, -n) both appear, and the
// visibility of the points has to choose.
PlanarMotions decompose_homography(const Mat3& H);

}  // namespace uno
