// Homography x_cur ~ H x_ref between normalised image planes: minimal and
// over-determined DLT with Hartley normalisation, and the Sampson error.
//
// For a scene plane n^T X_ref = d (n unit, d > 0) the true homography is
//   H = R_cur_ref + t_cur_ref n^T / d.
#pragma once

#include <algorithm>
#include <cstdint>
#include <span>

#include "geometry/capacity.hpp"
#include "uno/se3.hpp"

namespace uno {

// Squared Sampson distance of (x_ref, x_cur) to the homography's graph in
// (x_ref, y_ref, x_cur, y_cur): comparable with essential_sampson_sq (both are
// first-order geometric distances in the same 4-D space; this one has two
// constraints, so its inlier distribution is chi^2 with 2 DoF).
inline double homography_sampson_sq(const Mat3& H, const Vec3& x_ref, const Vec3& x_cur) {
  constexpr double kMinDeterminant = 1e-300;
  const Vec3 p = H * x_ref;
  const double e1 = x_cur.x() * p.z() - p.x();
  const double e2 = x_cur.y() * p.z() - p.y();
  // Rows of d(e1, e2)/d(x_ref, y_ref, x_cur, y_cur); the x_cur, y_cur parts are p.z on the diagonal.
  const double a1 = x_cur.x() * H(2, 0) - H(0, 0);
  const double b1 = x_cur.x() * H(2, 1) - H(0, 1);
  const double a2 = x_cur.y() * H(2, 0) - H(1, 0);
  const double b2 = x_cur.y() * H(2, 1) - H(1, 1);
  const double pz2 = p.z() * p.z();
  const double s11 = a1 * a1 + b1 * b1 + pz2;
  const double s12 = a1 * a2 + b1 * b2;
  const double s22 = a2 * a2 + b2 * b2 + pz2;
  const double det = s11 * s22 - s12 * s12;
  return (s22 * e1 * e1 - 2.0 * s12 * e1 * e2 + s11 * e2 * e2) / std::max(det, kMinDeterminant);
}

// H from four correspondences (none three collinear). false when the sample
// is degenerate. H is scaled to unit Frobenius norm.
bool solve_homography_4pt(const Vec3 (&x_ref)[kHomographySampleSize], const Vec3 (&x_cur)[kHomographySampleSize],
                          Mat3& H);

// Least-squares DLT over the points with mask[i] != 0 (at least 4).
bool fit_homography_dlt(std::span<const Vec3> x_ref, std::span<const Vec3> x_cur, std::span<const std::uint8_t> mask,
                        Mat3& H);

}  // namespace uno
