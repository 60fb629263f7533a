// Eigen first, see eigen_dense.hpp.
#include "geometry/five_point.hpp"

#include <array>
#include <cmath>
#include <complex>

#include "geometry/eigen_dense.hpp"
#include "geometry/levenberg_marquardt.hpp"

namespace uno {
namespace {

// Polynomials of degree <= 3 in the null-space coordinates (x, y, z) of
//   E = x X + y Y + z Z + W.
// The 10 cubic monomials come first: Gauss-Jordan elimination on them leaves
// the 10 monomials of degree <= 2 as the basis of the quotient ring, in which
// multiplication by x is the 10x10 action matrix whose eigenvectors are the
// solutions.
constexpr int kNumMonomials = 20;
constexpr int kNumCubic = 10;
constexpr int kNumBasis = kNumMonomials - kNumCubic;
constexpr int kFirstQuadratic = 10;  // x^2 ... 1
constexpr int kFirstLinear = 16;     // x, y, z, 1
constexpr int kNullDim = 4;

struct Exponent {
  int x, y, z;
};
constexpr Exponent kMonomials[kNumMonomials] = {
    {3, 0, 0}, {2, 1, 0}, {2, 0, 1}, {1, 2, 0}, {1, 1, 1}, {1, 0, 2}, {0, 3, 0}, {0, 2, 1}, {0, 1, 2}, {0, 0, 3},
    {2, 0, 0}, {1, 1, 0}, {1, 0, 1}, {0, 2, 0}, {0, 1, 1}, {0, 0, 2}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}, {0, 0, 0}};
constexpr int kMonomialX = 16;
constexpr int kMonomialY = 17;
constexpr int kMonomialZ = 18;
constexpr int kMonomialOne = 19;

constexpr int monomial_index(int ex, int ey, int ez) {
  for (int i = 0; i < kNumMonomials; ++i) {
    if (kMonomials[i].x == ex && kMonomials[i].y == ey && kMonomials[i].z == ez) return i;
  }
  return -1;  // degree above 3
}

// kProduct[i][j]: the monomial of kMonomials[i] * kMonomials[j], or -1.
constexpr auto kProduct = [] {
  std::array<std::array<int, kNumMonomials>, kNumMonomials> table{};
  for (int i = 0; i < kNumMonomials; ++i) {
    for (int j = 0; j < kNumMonomials; ++j) {
      table[i][j] = monomial_index(kMonomials[i].x + kMonomials[j].x, kMonomials[i].y + kMonomials[j].y,
                                   kMonomials[i].z + kMonomials[j].z);
    }
  }
  return table;
}();

using Poly = std::array<double, kNumMonomials>;

// a has no terms before a_first, b none before b_first; the caller keeps
// the total degree <= 3.
Poly multiply(const Poly& a, int a_first, const Poly& b, int b_first) {
  Poly out{};
  for (int i = a_first; i < kNumMonomials; ++i) {
    for (int j = b_first; j < kNumMonomials; ++j) out[kProduct[i][j]] += a[i] * b[j];
  }
  return out;
}

void add_scaled(Poly& acc, const Poly& p, double s) {
  for (int i = 0; i < kNumMonomials; ++i) acc[i] += s * p[i];
}

using PolyMat3 = std::array<std::array<Poly, 3>, 3>;

// The four null-space vectors of the 5x9 epipolar system, as 3x3 matrices.
std::array<Mat3, kNullDim> epipolar_null_space(const Vec3 (&x_ref)[kFivePointSampleSize],
                                               const Vec3 (&x_cur)[kFivePointSampleSize]) {
  // Row k of A times vec(E) (row-major) is x_cur_k^T E x_ref_k. The last
  // four columns of the full Q of A^T = QR span A's null space.
  Eigen::Matrix<double, 9, kFivePointSampleSize> At;
  for (int k = 0; k < kFivePointSampleSize; ++k) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) At(3 * i + j, k) = x_cur[k](i) * x_ref[k](j);
    }
  }
  const Eigen::HouseholderQR<Eigen::Matrix<double, 9, kFivePointSampleSize>> qr(At);
  const Eigen::Matrix<double, 9, 9> Q = qr.householderQ();
  std::array<Mat3, kNullDim> basis;
  for (int b = 0; b < kNullDim; ++b) {
    for (int i = 0; i < 3; ++i) {
      for (int j = 0; j < 3; ++j) basis[b](i, j) = Q(3 * i + j, kFivePointSampleSize + b);
    }
  }
  return basis;
}

using Constraints = Eigen::Matrix<double, kNumCubic, kNumMonomials>;

// The monomial vector at p and its derivative with respect to p.
void evaluate_monomials(const Vec3& p, Eigen::Matrix<double, kNumMonomials, 1>& m,
                        Eigen::Matrix<double, kNumMonomials, 3>& dm) {
  double pw[3][4];  // pw[d][k] = p(d)^k
  for (int d = 0; d < 3; ++d) {
    pw[d][0] = 1.0;
    for (int k = 1; k < 4; ++k) pw[d][k] = pw[d][k - 1] * p(d);
  }
  for (int i = 0; i < kNumMonomials; ++i) {
    const int e[3] = {kMonomials[i].x, kMonomials[i].y, kMonomials[i].z};
    m(i) = pw[0][e[0]] * pw[1][e[1]] * pw[2][e[2]];
    for (int d = 0; d < 3; ++d) {
      double v = e[d] == 0 ? 0.0 : static_cast<double>(e[d]);
      for (int k = 0; k < 3 && v != 0.0; ++k) v *= pw[k][k == d ? e[k] - 1 : e[k]];
      dm(i, d) = v;
    }
  }
}

// Gauss-Newton on the 10 constraints polishes a root from the eigen-solver
// (good to ~1e-9) to what the constraints' conditioning allows (~1e-14).
constexpr int kPolishIterations = 2;

// The 10 constraints at (x, y, z) as a least-squares problem for minimize_lm.
struct RootPolish {
  using State = Vec3;
  static constexpr int kDim = 3;
  const Constraints& M;

  double linearize(const Vec3& xyz, Mat3& JtJ, Vec3& Jtr) const {
    Eigen::Matrix<double, kNumMonomials, 1> m;
    Eigen::Matrix<double, kNumMonomials, 3> dm;
    evaluate_monomials(xyz, m, dm);
    const Eigen::Matrix<double, kNumCubic, 1> F = M * m;
    const Eigen::Matrix<double, kNumCubic, 3> J = M * dm;
    JtJ = J.transpose() * J;
    Jtr = J.transpose() * F;
    return F.squaredNorm();
  }
  double cost(const Vec3& xyz) const {
    Eigen::Matrix<double, kNumMonomials, 1> m;
    Eigen::Matrix<double, kNumMonomials, 3> dm;
    evaluate_monomials(xyz, m, dm);
    return (M * m).squaredNorm();
  }
  Vec3 retract(const Vec3& xyz, const Vec3& step) const { return xyz + step; }
};

void polish_root(const Constraints& M, Vec3& xyz) {
  LmOptions gauss_newton;
  gauss_newton.max_iterations = kPolishIterations;
  gauss_newton.initial_lambda = 0.0;
  gauss_newton.min_relative_decrease = 0.0;  // both steps are wanted: each gains digits
  minimize_lm(RootPolish{M}, xyz, gauss_newton);
}

// The 10 cubic constraints on (x, y, z): det(E) = 0 and the trace
// constraint 2 E E^T E - tr(E E^T) E = 0, as rows of a 10x20 matrix.
Constraints cubic_constraints(const std::array<Mat3, kNullDim>& basis) {
  PolyMat3 E{};
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      E[i][j][kMonomialX] = basis[0](i, j);
      E[i][j][kMonomialY] = basis[1](i, j);
      E[i][j][kMonomialZ] = basis[2](i, j);
      E[i][j][kMonomialOne] = basis[3](i, j);
    }
  }
  Constraints M;

  Poly det{};
  for (int j = 0; j < 3; ++j) {
    const int j1 = (j + 1) % 3;
    const int j2 = (j + 2) % 3;
    Poly minor = multiply(E[1][j1], kFirstLinear, E[2][j2], kFirstLinear);
    add_scaled(minor, multiply(E[1][j2], kFirstLinear, E[2][j1], kFirstLinear), -1.0);
    add_scaled(det, multiply(minor, kFirstQuadratic, E[0][j], kFirstLinear), 1.0);
  }
  for (int m = 0; m < kNumMonomials; ++m) M(0, m) = det[m];

  PolyMat3 EEt{};
  for (int i = 0; i < 3; ++i) {
    for (int j = i; j < 3; ++j) {
      Poly s{};
      for (int k = 0; k < 3; ++k) add_scaled(s, multiply(E[i][k], kFirstLinear, E[j][k], kFirstLinear), 1.0);
      EEt[i][j] = s;
      EEt[j][i] = s;
    }
  }
  Poly half_trace{};
  for (int i = 0; i < 3; ++i) add_scaled(half_trace, EEt[i][i], 0.5);
  // (E E^T - tr/2) E = 0 is the trace constraint divided by two.
  for (int i = 0; i < 3; ++i) {
    for (int j = 0; j < 3; ++j) {
      Poly c{};
      for (int k = 0; k < 3; ++k) add_scaled(c, multiply(EEt[i][k], kFirstQuadratic, E[k][j], kFirstLinear), 1.0);
      add_scaled(c, multiply(half_trace, kFirstQuadratic, E[i][j], kFirstLinear), -1.0);
      for (int m = 0; m < kNumMonomials; ++m) M(1 + 3 * i + j, m) = c[m];
    }
  }
  return M;
}

// A real eigenvalue's imaginary part is rounding noise well below this
// (relative to its magnitude); a genuine complex pair is far above it.
constexpr double kImaginaryTolerance = 1e-8;
constexpr double kMinHomogeneousScale = 1e-12;

}  // namespace

int solve_five_point(const Vec3 (&x_ref)[kFivePointSampleSize], const Vec3 (&x_cur)[kFivePointSampleSize],
                     Mat3 (&E_out)[kFivePointMaxSolutions]) {
  const std::array<Mat3, kNullDim> basis = epipolar_null_space(x_ref, x_cur);
  const Constraints M = cubic_constraints(basis);

  // Gauss-Jordan on the cubic block: cubic = -C * basis monomials.
  const Eigen::PartialPivLU<Eigen::Matrix<double, kNumCubic, kNumCubic>> lu(M.leftCols<kNumCubic>());
  const Eigen::Matrix<double, kNumCubic, kNumBasis> C = lu.solve(M.rightCols<kNumBasis>());
  if (!C.allFinite()) return 0;

  // Row k: x * basis_k expressed in the basis.
  Eigen::Matrix<double, kNumBasis, kNumBasis> action = Eigen::Matrix<double, kNumBasis, kNumBasis>::Zero();
  for (int k = 0; k < kNumBasis; ++k) {
    const int product = kProduct[kMonomialX][kFirstQuadratic + k];
    if (product < kNumCubic) {
      action.row(k) = -C.row(product);
    } else {
      action(k, product - kFirstQuadratic) = 1.0;
    }
  }

  const Eigen::EigenSolver<Eigen::Matrix<double, kNumBasis, kNumBasis>> eig(action, true);
  if (eig.info() != Eigen::Success) return 0;
  // eigenvectors() returns a matrix by value: keep it, a column view of
  // the temporary would dangle.
  const Eigen::Matrix<std::complex<double>, kNumBasis, kNumBasis> vectors = eig.eigenvectors();
  int count = 0;
  for (int s = 0; s < kNumBasis; ++s) {
    const std::complex<double> lambda = eig.eigenvalues()(s);
    if (std::abs(lambda.imag()) > kImaginaryTolerance * std::max(1.0, std::abs(lambda.real()))) continue;
    const auto v = vectors.col(s);
    const std::complex<double> w = v(kMonomialOne - kFirstQuadratic);
    if (std::abs(w) < kMinHomogeneousScale * v.norm()) continue;  // solution at infinity
    Vec3 xyz((v(kMonomialX - kFirstQuadratic) / w).real(), (v(kMonomialY - kFirstQuadratic) / w).real(),
             (v(kMonomialZ - kFirstQuadratic) / w).real());
    polish_root(M, xyz);
    const Mat3 E = xyz.x() * basis[0] + xyz.y() * basis[1] + xyz.z() * basis[2] + basis[3];
    const double norm = E.norm();
    if (!(norm > 0) || !std::isfinite(norm)) continue;
    E_out[count++] = E / norm;
  }
  return count;
}

}  // namespace uno
