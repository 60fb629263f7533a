#include "geometry/eigen_dense.hpp"

#include "geometry/homography_decomposition.hpp"

#include <algorithm>
#include <cmath>

namespace uno {
namespace {

// Relative gap between singular values below which they count as equal.
constexpr double kEqualSingularValues = 1e-9;
// A factorisation must reproduce H to this (H has unit middle singular value).
constexpr double kFactorisationTolerance = 1e-6;

}  // namespace

Mat3 normalise_homography(const Mat3& H, std::span<const Vec3> x_ref, std::span<const std::uint8_t> mask) {
  const Eigen::JacobiSVD<Mat3> svd(H);
  Mat3 Hn = H / svd.singularValues()(1);
  int positive = 0, negative = 0;
  for (std::size_t i = 0; i < x_ref.size(); ++i) {
    if (mask[i] == 0) continue;
    const double z = Hn.row(2).dot(x_ref[i]);
    positive += z > 0 ? 1 : 0;
    negative += z < 0 ? 1 : 0;
  }
  if (negative > positive) Hn = -Hn;
  return Hn;
}

PlanarMotions decompose_homography(const Mat3& H) {
  // H = U diag(d1, d2, d3) V^T, d2 = 1. With s = det(U) det(V), the problem
  // reduces to diag(d) = s R' + t' n'^T with n' = (x1, 0, x3); the branch of
  // the sign of d' is fixed by s because H already has its physical sign.
  const Eigen::JacobiSVD<Mat3> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Mat3& U = svd.matrixU();
  const Mat3& V = svd.matrixV();
  const double d1 = svd.singularValues()(0);
  const double d2 = svd.singularValues()(1);
  const double d3 = svd.singularValues()(2);
  const double s = U.determinant() * V.determinant() > 0 ? 1.0 : -1.0;

  PlanarMotions out;
  if (d1 - d3 <= kEqualSingularValues * d1) {
    out.pure_rotation = true;
    out.motions[0].R_cur_ref = s * U * V.transpose();
    out.count = 1;
    return out;
  }
  const double d1s = d1 * d1, d2s = d2 * d2, d3s = d3 * d3;
  const double aux1 = std::sqrt(std::max(0.0, (d1s - d2s) / (d1s - d3s)));
  const double aux3 = std::sqrt(std::max(0.0, (d2s - d3s) / (d1s - d3s)));
  for (int sign1 = -1; sign1 <= 1; sign1 += 2) {
    for (int sign3 = -1; sign3 <= 1; sign3 += 2) {
      const double x1 = sign1 * aux1;
      const double x3 = sign3 * aux3;
      Mat3 Rp = Mat3::Identity();
      Vec3 tp;
      if (s > 0) {  // d' = +d2
        const double c = (d2s + d1 * d3) / ((d1 + d3) * d2);
        const double sn = (d1 - d3) * x1 * x3 / d2;
        Rp << c, 0, -sn, 0, 1, 0, sn, 0, c;
        tp = Vec3(x1, 0, -x3) * ((d1 - d3) / d2);
      } else {  // d' = -d2
        const double c = (d1 * d3 - d2s) / ((d1 - d3) * d2);
        const double sn = (d1 + d3) * x1 * x3 / d2;
        Rp << c, 0, sn, 0, -1, 0, sn, 0, -c;
        tp = Vec3(x1, 0, x3) * ((d1 + d3) / d2);
      }
      PlanarMotion m;
      m.R_cur_ref = s * U * Rp * V.transpose();
      m.t_over_d = U * tp;
      m.n_ref = V * Vec3(x1, 0, x3);
      // Keep only exact factorisations: the formulas also produce those of
      // -H when the singular values are nearly repeated.
      if ((m.R_cur_ref + m.t_over_d * m.n_ref.transpose() - H / d2).norm() > kFactorisationTolerance) continue;
      if (out.count < kMaxPlanarMotions) out.motions[out.count++] = m;
    }
  }
  return out;
}

}  // namespace uno
