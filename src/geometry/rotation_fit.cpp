#include "geometry/eigen_dense.hpp"

#include "geometry/rotation_fit.hpp"

namespace uno {
namespace {

// Second singular value of the correlation below this: one bearing
// direction only, rotation about it unobservable.
constexpr double kMinSecondSingularValue = 1e-12;

}  // namespace

bool fit_rotation(std::span<const Vec3> x_ref, std::span<const Vec3> x_cur, std::span<const std::uint8_t> mask,
                  Mat3& R_cur_ref) {
  Mat3 M = Mat3::Zero();
  int count = 0;
  for (std::size_t i = 0; i < x_ref.size(); ++i) {
    if (mask[i] == 0) continue;
    M += x_cur[i].normalized() * x_ref[i].normalized().transpose();
    ++count;
  }
  if (count < 2) return false;
  const Eigen::JacobiSVD<Mat3> svd(M, Eigen::ComputeFullU | Eigen::ComputeFullV);
  if (svd.singularValues()(1) < kMinSecondSingularValue * count) return false;
  const Mat3& U = svd.matrixU();
  const Mat3& V = svd.matrixV();
  Mat3 S = Mat3::Identity();
  S(2, 2) = (U * V.transpose()).determinant() > 0 ? 1.0 : -1.0;
  R_cur_ref = U * S * V.transpose();
  return true;
}

}  // namespace uno
