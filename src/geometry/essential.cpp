#include "geometry/eigen_dense.hpp"

#include "geometry/essential.hpp"

namespace uno {

std::array<PoseCandidate, kEssentialDecompositions> decompose_essential(const Mat3& E) {
  // Hartley & Zisserman, result 9.19: E = U diag(1,1,0) V^T, R = U W V^T or
  // U W^T V^T, t = +-u3. U and V are made proper rotations first; flipping
  // the sign of either only flips the sign of E, which is unobservable.
  const Eigen::JacobiSVD<Mat3> svd(E, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 U = svd.matrixU();
  Mat3 V = svd.matrixV();
  if (U.determinant() < 0) U = -U;
  if (V.determinant() < 0) V = -V;
  Mat3 W;
  W << 0, -1, 0, 1, 0, 0, 0, 0, 1;
  const Mat3 R1 = U * W * V.transpose();
  const Mat3 R2 = U * W.transpose() * V.transpose();
  const Vec3 t = U.col(2);
  return {PoseCandidate{R1, t}, PoseCandidate{R1, -t}, PoseCandidate{R2, t}, PoseCandidate{R2, -t}};
}

}  // namespace uno
