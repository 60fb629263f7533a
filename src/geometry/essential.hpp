// Essential-matrix helpers: the Sampson error used for scoring and
// refinement, the pose -> E map and the four-fold decomposition E -> (R, t).
//
// Convention: X_cur = R_cur_ref X_ref + t_cur_ref, E = [t]_x R,
// x_cur^T E x_ref = 0 for homogeneous normalised points.
#pragma once

#include <algorithm>
#include <array>

#include "uno/se3.hpp"

namespace uno {

// Squared Sampson distance of (x_ref, x_cur) to the epipolar variety: the
// first-order squared distance in (x_ref, y_ref, x_cur, y_cur), normalised units.
inline double essential_sampson_sq(const Mat3& E, const Vec3& x_ref, const Vec3& x_cur) {
  // A point pair sitting exactly on both epipoles has no defined distance;
  // the floor keeps the division finite there.
  constexpr double kMinDenominator = 1e-300;
  const Vec3 Ex = E * x_ref;
  const Vec3 Etx = E.transpose() * x_cur;
  const double e = x_cur.dot(Ex);
  const double d = Ex.x() * Ex.x() + Ex.y() * Ex.y() + Etx.x() * Etx.x() + Etx.y() * Etx.y();
  return e * e / std::max(d, kMinDenominator);
}

inline Mat3 essential_from_pose(const Mat3& R_cur_ref, const Vec3& t_cur_ref) { return hat(t_cur_ref) * R_cur_ref; }

struct PoseCandidate {
  Mat3 R_cur_ref = Mat3::Identity();
  Vec3 t_cur_ref = Vec3::Zero();
};

constexpr int kEssentialDecompositions = 4;

// The four (R, t) with E ~ [t]_x R, |t| = 1: (R1, t), (R1, -t), (R2, t), (R2, -t).
std::array<PoseCandidate, kEssentialDecompositions> decompose_essential(const Mat3& E);

}  // namespace uno
