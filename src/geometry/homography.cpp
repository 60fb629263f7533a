#include "geometry/eigen_dense.hpp"

#include "geometry/homography.hpp"

#include <cmath>

namespace uno {
namespace {

using Vec9 = Eigen::Matrix<double, 9, 1>;

// Hartley normalisation: centroid to the origin, mean distance sqrt(2).
struct Normaliser {
  Mat3 T = Mat3::Identity();
  bool ok = false;
};

constexpr double kMinSpread = 1e-12;

// for_each_point(f) calls f(point) on every point of the set.
template <typename ForEachPoint>
Normaliser hartley_normaliser(ForEachPoint for_each_point) {
  Normaliser out;
  int count = 0;
  double cx = 0, cy = 0;
  for_each_point([&](const Vec3& p) {
    cx += p.x();
    cy += p.y();
    ++count;
  });
  if (count == 0) return out;
  cx /= count;
  cy /= count;
  double spread = 0;
  for_each_point([&](const Vec3& p) { spread += std::sqrt((p.x() - cx) * (p.x() - cx) + (p.y() - cy) * (p.y() - cy)); });
  spread /= count;
  if (!(spread > kMinSpread)) return out;
  const double s = std::sqrt(2.0) / spread;
  out.T << s, 0, -s * cx, 0, s, -s * cy, 0, 0, 1;
  out.ok = true;
  return out;
}

// The two DLT rows of one correspondence, for h = vec(H) row-major.
void dlt_rows(const Vec3& r, const Vec3& c, Vec9& row1, Vec9& row2) {
  row1 << -r.x(), -r.y(), -1, 0, 0, 0, c.x() * r.x(), c.x() * r.y(), c.x();
  row2 << 0, 0, 0, -r.x(), -r.y(), -1, c.y() * r.x(), c.y() * r.y(), c.y();
}

Mat3 denormalise(const Vec9& h, const Normaliser& n_ref, const Normaliser& n_cur) {
  Mat3 Hn;
  Hn << h(0), h(1), h(2), h(3), h(4), h(5), h(6), h(7), h(8);
  const Mat3 H = n_cur.T.inverse() * Hn * n_ref.T;
  return H / H.norm();
}

// |det| of three points below this (after normalisation) is a collinear triple.
constexpr double kMinTripleDeterminant = 1e-6;

}  // namespace

bool solve_homography_4pt(const Vec3 (&x_ref)[kHomographySampleSize], const Vec3 (&x_cur)[kHomographySampleSize],
                          Mat3& H) {
  const Normaliser n_ref = hartley_normaliser([&](auto&& f) {
    for (const Vec3& p : x_ref) f(p);
  });
  const Normaliser n_cur = hartley_normaliser([&](auto&& f) {
    for (const Vec3& p : x_cur) f(p);
  });
  if (!n_ref.ok || !n_cur.ok) return false;
  Vec3 r[kHomographySampleSize], c[kHomographySampleSize];
  for (int i = 0; i < kHomographySampleSize; ++i) {
    r[i] = n_ref.T * x_ref[i];
    c[i] = n_cur.T * x_cur[i];
  }
  for (int skip = 0; skip < kHomographySampleSize; ++skip) {
    Mat3 ref_triple, cur_triple;
    for (int i = 0, col = 0; i < kHomographySampleSize; ++i) {
      if (i == skip) continue;
      ref_triple.col(col) = r[i];
      cur_triple.col(col) = c[i];
      ++col;
    }
    if (std::abs(ref_triple.determinant()) < kMinTripleDeterminant) return false;
    if (std::abs(cur_triple.determinant()) < kMinTripleDeterminant) return false;
  }
  // The null vector of the 8x9 system is the last column of Q in A^T = QR.
  Eigen::Matrix<double, 9, 2 * kHomographySampleSize> At;
  for (int i = 0; i < kHomographySampleSize; ++i) {
    Vec9 row1, row2;
    dlt_rows(r[i], c[i], row1, row2);
    At.col(2 * i) = row1;
    At.col(2 * i + 1) = row2;
  }
  const Eigen::HouseholderQR<Eigen::Matrix<double, 9, 2 * kHomographySampleSize>> qr(At);
  const Vec9 h = qr.householderQ() * Vec9::Unit(8);
  H = denormalise(h, n_ref, n_cur);
  return H.allFinite();
}

bool fit_homography_dlt(std::span<const Vec3> x_ref, std::span<const Vec3> x_cur, std::span<const std::uint8_t> mask,
                        Mat3& H) {
  const int n = static_cast<int>(x_ref.size());
  int count = 0;
  for (int i = 0; i < n; ++i) count += mask[i] != 0 ? 1 : 0;
  if (count < kHomographySampleSize) return false;
  auto masked = [&](std::span<const Vec3> points) {
    return [&mask, points, n](auto&& f) {
      for (int i = 0; i < n; ++i) {
        if (mask[i] != 0) f(points[i]);
      }
    };
  };
  const Normaliser n_ref = hartley_normaliser(masked(x_ref));
  const Normaliser n_cur = hartley_normaliser(masked(x_cur));
  if (!n_ref.ok || !n_cur.ok) return false;

  Eigen::Matrix<double, 9, 9> AtA = Eigen::Matrix<double, 9, 9>::Zero();
  for (int i = 0; i < n; ++i) {
    if (mask[i] == 0) continue;
    Vec9 row1, row2;
    dlt_rows(n_ref.T * x_ref[i], n_cur.T * x_cur[i], row1, row2);
    AtA += row1 * row1.transpose() + row2 * row2.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, 9, 9>> eig(AtA);
  if (eig.info() != Eigen::Success) return false;
  H = denormalise(eig.eigenvectors().col(0), n_ref, n_cur);  // eigenvalues ascend
  return H.allFinite();
}

}  // namespace uno
