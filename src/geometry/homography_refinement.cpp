#include "geometry/homography_refinement.hpp"

#include <cmath>

#include "geometry/eigen_dense.hpp"
#include "geometry/robust_correspondences.hpp"

namespace uno {
namespace {

using Vec9 = Eigen::Matrix<double, 9, 1>;
using Mat98 = Eigen::Matrix<double, 9, 8>;
using Mat23 = Eigen::Matrix<double, 2, 3>;

Vec9 to_vec(const Mat3& H) {
  Vec9 h;
  h << H(0, 0), H(0, 1), H(0, 2), H(1, 0), H(1, 1), H(1, 2), H(2, 0), H(2, 1), H(2, 2);
  return h;
}

Mat3 to_mat(const Vec9& h) {
  Mat3 H;
  H << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
  return H;
}

// Orthonormal basis of the complement of the unit vector h: the columns of
// the Householder reflection mapping h to +-e_k, without column k.
Mat98 tangent_basis(const Vec9& h) {
  Eigen::Index k = 0;
  h.cwiseAbs().maxCoeff(&k);
  Vec9 v = h;
  v(k) += h(k) >= 0 ? 1.0 : -1.0;
  const Eigen::Matrix<double, 9, 9> P =
      Eigen::Matrix<double, 9, 9>::Identity() - (2.0 / v.squaredNorm()) * v * v.transpose();
  Mat98 B;
  for (int col = 0, out = 0; col < 9; ++col) {
    if (col != k) B.col(out++) = P.col(col);
  }
  return B;
}

// d pi(p) / dp for pi(p) = (p.x / p.z, p.y / p.z).
Mat23 projection_jacobian(const Vec3& p) {
  const double iz = 1.0 / p.z();
  Mat23 J;
  J << iz, 0, -p.x() * iz * iz, 0, iz, -p.y() * iz * iz;
  return J;
}

// |H x|_z below this: the point maps to infinity, its transfer error is meaningless.
constexpr double kMinProjectiveDepth = 1e-9;

class TransferProblem {
 public:
  using State = Mat3;
  static constexpr int kDim = 8;
  using MatD = Eigen::Matrix<double, kDim, kDim>;
  using VecD = Eigen::Matrix<double, kDim, 1>;

  TransferProblem(std::span<const Vec3> x_ref, std::span<const Vec3> x_cur, std::span<const std::uint8_t> mask,
                  double cauchy_scale)
      : pairs_(x_ref, x_cur, mask, cauchy_scale) {}

  double cost(const State& H) const {
    const Mat3 G = H.inverse();
    double c = 0;
    pairs_.for_each([&](const Vec3& xr, const Vec3& xc) {
      const Vec3 p = H * xr;
      const Vec3 q = G * xc;
      if (std::abs(p.z()) < kMinProjectiveDepth || std::abs(q.z()) < kMinProjectiveDepth) return;
      c += pairs_.loss((p.hnormalized() - xc.head<2>()).squaredNorm() + (q.hnormalized() - xr.head<2>()).squaredNorm());
    });
    return 0.5 * c;
  }

  double linearize(const State& H, MatD& JtJ, VecD& Jtr) const {
    const Mat3 G = H.inverse();
    const Mat98 B = tangent_basis(to_vec(H));
    JtJ.setZero();
    Jtr.setZero();
    double c = 0;
    pairs_.for_each([&](const Vec3& xr, const Vec3& xc) {
      const Vec3 p = H * xr;
      const Vec3 q = G * xc;
      if (std::abs(p.z()) < kMinProjectiveDepth || std::abs(q.z()) < kMinProjectiveDepth) return;
      const Vec2 r_fwd = p.hnormalized() - xc.head<2>();
      const Vec2 r_bwd = q.hnormalized() - xr.head<2>();
      // Forward: dp/dH_ij = e_i xr_j. Backward: d(G xc)/dH_ij = -G e_i q_j.
      const Mat23 Jp = projection_jacobian(p);
      const Mat23 JqG = projection_jacobian(q) * G;
      Eigen::Matrix<double, 4, 9> J9;
      for (int a = 0; a < 3; ++a) {
        for (int b = 0; b < 3; ++b) {
          J9.block<2, 1>(0, 3 * a + b) = Jp.col(a) * xr(b);
          J9.block<2, 1>(2, 3 * a + b) = -JqG.col(a) * q(b);
        }
      }
      const Eigen::Matrix<double, 4, kDim> J = J9 * B;
      Eigen::Matrix<double, 4, 1> r;
      r << r_fwd, r_bwd;
      const double w = pairs_.weight(r.squaredNorm());
      JtJ += w * J.transpose() * J;
      Jtr += w * J.transpose() * r;
      c += pairs_.loss(r.squaredNorm());
    });
    return 0.5 * c;
  }

  State retract(const State& H, const VecD& delta) const {
    const Vec9 h = to_vec(H);
    return to_mat((h + tangent_basis(h) * delta).normalized());
  }

 private:
  RobustCorrespondences pairs_;
};

}  // namespace

LmSummary refine_homography(std::span<const Vec3> x_ref, std::span<const Vec3> x_cur,
                            std::span<const std::uint8_t> mask, Mat3& H, const LmOptions& options,
                            double cauchy_scale) {
  H /= H.norm();
  const TransferProblem problem(x_ref, x_cur, mask, cauchy_scale);
  return minimize_lm(problem, H, options);
}

}  // namespace uno
