#include "pose/p3p.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Eigenvalues>
#include <Eigen/LU>

#include "pose/polynomial_roots.hpp"

namespace uno {
namespace {

// |sin| of the triangle angle (world) / of the bearing triple product below
// which the configuration is treated as degenerate.
constexpr double kMinWorldTriangleSine = 1e-8;
constexpr double kMinBearingTripleProduct = 1e-10;
constexpr int kLambdaPolishIterations = 5;
// Relative residual of the cosine equations above which a root is spurious.
constexpr double kMaxRelativeResidual = 1e-6;
// Depth vectors closer than this (relative) are the same solution.
constexpr double kDuplicateRelativeDistance = 1e-9;

struct CosineSystem {
  double b12, b13, b23;  // -2 cos(angle between bearings i and j)
  double a12, a13, a23;  // squared world distances, normalised to sum 1
};

// The three equations f_ij = li^2 + lj^2 + b_ij li lj - a_ij.
Vec3 cosine_residual(const CosineSystem& s, const Vec3& l) {
  return Vec3(l(0) * l(0) + l(1) * l(1) + s.b12 * l(0) * l(1) - s.a12,
              l(0) * l(0) + l(2) * l(2) + s.b13 * l(0) * l(2) - s.a13,
              l(1) * l(1) + l(2) * l(2) + s.b23 * l(1) * l(2) - s.a23);
}

// Gauss-Newton (square system: Newton) on the depths; stops when a step no longer helps.
// Own loop, not minimize_lm: the system is square and solved by LU, not through the normal equations.
Vec3 polish_depths(const CosineSystem& s, Vec3 l) {
  Vec3 f = cosine_residual(s, l);
  for (int it = 0; it < kLambdaPolishIterations; ++it) {
    Mat3 J;
    J << 2.0 * l(0) + s.b12 * l(1), 2.0 * l(1) + s.b12 * l(0), 0.0,  //
        2.0 * l(0) + s.b13 * l(2), 0.0, 2.0 * l(2) + s.b13 * l(0),    //
        0.0, 2.0 * l(1) + s.b23 * l(2), 2.0 * l(2) + s.b23 * l(1);
    const Eigen::FullPivLU<Mat3> lu(J);
    if (!lu.isInvertible()) break;
    const Vec3 l_new = l - lu.solve(f);
    const Vec3 f_new = cosine_residual(s, l_new);
    if (!(f_new.squaredNorm() < f.squaredNorm())) break;
    l = l_new;
    f = f_new;
  }
  return l;
}

Mat3 adjugate(const Mat3& m) {
  Mat3 adj;
  adj << m(1, 1) * m(2, 2) - m(1, 2) * m(2, 1), m(0, 2) * m(2, 1) - m(0, 1) * m(2, 2),
      m(0, 1) * m(1, 2) - m(0, 2) * m(1, 1),  //
      m(1, 2) * m(2, 0) - m(1, 0) * m(2, 2), m(0, 0) * m(2, 2) - m(0, 2) * m(2, 0),
      m(0, 2) * m(1, 0) - m(0, 0) * m(1, 2),  //
      m(1, 0) * m(2, 1) - m(1, 1) * m(2, 0), m(0, 1) * m(2, 0) - m(0, 0) * m(2, 1),
      m(0, 0) * m(1, 1) - m(0, 1) * m(1, 0);
  return adj;
}

// Orthonormal frame of a point triad: first axis along p1 - p0, third along the normal.
Mat3 triad_frame(const Vec3& p0, const Vec3& p1, const Vec3& p2) {
  const Vec3 e1 = (p1 - p0).normalized();
  const Vec3 e3 = (p1 - p0).cross(p2 - p0).normalized();
  Mat3 F;
  F.col(0) = e1;
  F.col(1) = e3.cross(e1);
  F.col(2) = e3;
  return F;
}

// Directions u = (u0, u1) with u^T Q u = 0 (up to scale); returns the count.
int null_directions(const Eigen::Matrix2d& Q, Eigen::Vector2d (&dirs)[2]) {
  const double q00 = Q(0, 0), q01 = Q(0, 1), q11 = Q(1, 1);
  double roots[2];
  if (std::abs(q00) >= std::abs(q11)) {
    const int n = solve_quadratic_real(q00, 2.0 * q01, q11, roots);  // u = (r, 1)
    for (int i = 0; i < n; ++i) dirs[i] = Eigen::Vector2d(roots[i], 1.0);
    return n;
  }
  const int n = solve_quadratic_real(q11, 2.0 * q01, q00, roots);  // u = (1, r)
  for (int i = 0; i < n; ++i) dirs[i] = Eigen::Vector2d(1.0, roots[i]);
  return n;
}

// Scales a positive depth direction so that the best-conditioned cosine equation holds.
bool scale_depths(const CosineSystem& s, const Vec3& v, Vec3* l) {
  const double q12 = v(0) * v(0) + v(1) * v(1) + s.b12 * v(0) * v(1);
  const double q13 = v(0) * v(0) + v(2) * v(2) + s.b13 * v(0) * v(2);
  const double q23 = v(1) * v(1) + v(2) * v(2) + s.b23 * v(1) * v(2);
  double q = q12, a = s.a12;
  if (q13 > q) q = q13, a = s.a13;
  if (q23 > q) q = q23, a = s.a23;
  if (!(q > 0.0)) return false;
  *l = std::sqrt(a / q) * v;
  return true;
}

class DepthCollector {
 public:
  bool full() const { return count_ == kMaxP3pSolutions; }
  int count() const { return count_; }
  const Vec3& operator[](int i) const { return depths_[i]; }
  void add(const Vec3& l) {
    for (int i = 0; i < count_; ++i) {
      if ((depths_[i] - l).norm() <= kDuplicateRelativeDistance * l.norm()) return;
    }
    if (!full()) depths_[count_++] = l;
  }

 private:
  Vec3 depths_[kMaxP3pSolutions];
  int count_ = 0;
};

// Intersects the line n . Lambda = 0 with the conic Lambda^T D Lambda = 0 and
// keeps the positive, consistent depth vectors.
void intersect_line(const CosineSystem& s, const Mat3& D1, const Mat3& D2, const Vec3& n, DepthCollector* out) {
  int k = 0;
  n.cwiseAbs().maxCoeff(&k);
  const int i = (k + 1) % 3, j = (k + 2) % 3;
  Eigen::Matrix<double, 3, 2> L = Eigen::Matrix<double, 3, 2>::Zero();
  L(i, 0) = 1.0;
  L(j, 1) = 1.0;
  L(k, 0) = -n(i) / n(k);
  L(k, 1) = -n(j) / n(k);
  // On the line D1 and D2 are proportional (D1 + gamma D2 vanishes there): use the larger.
  const Eigen::Matrix2d Q1 = L.transpose() * D1 * L;
  const Eigen::Matrix2d Q2 = L.transpose() * D2 * L;
  const Eigen::Matrix2d& Q = Q1.squaredNorm() >= Q2.squaredNorm() ? Q1 : Q2;
  Eigen::Vector2d dirs[2];
  const int n_dirs = null_directions(Q, dirs);
  for (int d = 0; d < n_dirs && !out->full(); ++d) {
    Vec3 v = L * dirs[d];
    if (v.sum() < 0.0) v = -v;
    if (!(v.minCoeff() > 0.0)) continue;
    Vec3 l;
    if (!scale_depths(s, v, &l)) continue;
    l = polish_depths(s, l);
    if (!(l.minCoeff() > 0.0) || !(cosine_residual(s, l).norm() <= kMaxRelativeResidual)) continue;
    out->add(l);
  }
}

// A degenerate member D0 of the pencil D1 + gamma D2 that is a real line
// pair; false if none of the cubic's real roots gives one.
bool degenerate_line_pair(const Mat3& D1, const Mat3& D2, Vec3* n_plus, Vec3* n_minus) {
  const double c3 = D2.determinant();
  const double c2 = (adjugate(D2) * D1).trace();
  const double c1 = (adjugate(D1) * D2).trace();
  const double c0 = D1.determinant();
  double gammas[kMaxCubicRoots];
  const int n_gammas = solve_cubic_real(c3, c2, c1, c0, gammas);
  for (int r = 0; r < n_gammas; ++r) {
    const Mat3 D0 = D1 + gammas[r] * D2;
    const Eigen::SelfAdjointEigenSolver<Mat3> eig(D0);
    if (eig.info() != Eigen::Success) continue;
    // Eigenvalues ascending: a real line pair has one negative, one ~zero, one positive.
    const Vec3& sigma = eig.eigenvalues();
    if (!(sigma(0) < 0.0 && sigma(2) > 0.0)) continue;
    const double null_abs = std::abs(sigma(1));
    if (!(null_abs < std::min(-sigma(0), sigma(2)))) continue;
    const Vec3 e_pos = eig.eigenvectors().col(2) * std::sqrt(sigma(2));
    const Vec3 e_neg = eig.eigenvectors().col(0) * std::sqrt(-sigma(0));
    // sigma2 p2^2 + sigma0 p0^2 = (e_pos.L - e_neg.L)(e_pos.L + e_neg.L).
    *n_plus = e_pos + e_neg;
    *n_minus = e_pos - e_neg;
    return true;
  }
  return false;
}

}  // namespace

int solve_p3p(const Vec3 (&p_world)[3], const Vec3 (&bearing)[3], SE3 (&T_cam_world_out)[kMaxP3pSolutions]) {
  Vec3 y[3];
  for (int i = 0; i < 3; ++i) {
    const double len = bearing[i].norm();
    if (!(len > 0.0) || !std::isfinite(len)) return 0;
    y[i] = bearing[i] / len;
  }
  const Vec3 d12 = p_world[0] - p_world[1];
  const Vec3 d13 = p_world[0] - p_world[2];
  const Vec3 d23 = p_world[1] - p_world[2];
  const double a12 = d12.squaredNorm(), a13 = d13.squaredNorm(), a23 = d23.squaredNorm();
  const double area2 = d12.cross(d13).squaredNorm();
  if (!(area2 > kMinWorldTriangleSine * kMinWorldTriangleSine * a12 * a13)) return 0;
  if (!(std::abs(y[0].dot(y[1].cross(y[2]))) > kMinBearingTripleProduct)) return 0;

  // Distances normalised to sum 1 keep the cubic's coefficients near unit scale.
  const double scale2 = a12 + a13 + a23;
  CosineSystem s{-2.0 * y[0].dot(y[1]), -2.0 * y[0].dot(y[2]), -2.0 * y[1].dot(y[2]),
                 a12 / scale2,          a13 / scale2,          a23 / scale2};
  Mat3 M12, M13, M23;
  M12 << 1.0, 0.5 * s.b12, 0.0, 0.5 * s.b12, 1.0, 0.0, 0.0, 0.0, 0.0;
  M13 << 1.0, 0.0, 0.5 * s.b13, 0.0, 0.0, 0.0, 0.5 * s.b13, 0.0, 1.0;
  M23 << 0.0, 0.0, 0.0, 0.0, 1.0, 0.5 * s.b23, 0.0, 0.5 * s.b23, 1.0;
  const Mat3 D1 = s.a23 * M12 - s.a12 * M23;
  const Mat3 D2 = s.a23 * M13 - s.a13 * M23;

  Vec3 n_plus, n_minus;
  if (!degenerate_line_pair(D1, D2, &n_plus, &n_minus)) return 0;
  DepthCollector depths;
  intersect_line(s, D1, D2, n_plus, &depths);
  intersect_line(s, D1, D2, n_minus, &depths);

  const Mat3 F_world = triad_frame(p_world[0], p_world[1], p_world[2]);
  const Vec3 centroid_world = (p_world[0] + p_world[1] + p_world[2]) / 3.0;
  const double scale = std::sqrt(scale2);
  int n_out = 0;
  for (int i = 0; i < depths.count(); ++i) {
    const Vec3 l = depths[i] * scale;
    const Vec3 p_cam[3] = {l(0) * y[0], l(1) * y[1], l(2) * y[2]};
    const Mat3 R_cam_world = triad_frame(p_cam[0], p_cam[1], p_cam[2]) * F_world.transpose();
    const Vec3 centroid_cam = (p_cam[0] + p_cam[1] + p_cam[2]) / 3.0;
    const SE3 T(R_cam_world, centroid_cam - R_cam_world * centroid_world);
    if (!T.rotation().allFinite() || !T.translation().allFinite()) continue;
    T_cam_world_out[n_out++] = T;
  }
  return n_out;
}

}  // namespace uno
