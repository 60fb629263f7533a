// Least-squares similarity between two point sets: S. Umeyama, "Least-
// squares estimation of transformation parameters between two point
// patterns", IEEE TPAMI 13(4), 1991, eqs. (38)-(42).
#include <cmath>
#include <string>

#include <Eigen/SVD>

#include "uno/tools/eval.hpp"

namespace uno {
namespace {

constexpr std::size_t kMinAlignmentPoints = 3;
// A point set whose RMS spread about its centroid is below this fraction of
// its distance from the origin is one point, up to rounding.
constexpr double kMinRelativeSpread = 1e-12;

Vec3 centroid(const std::vector<Vec3>& points) {
  Vec3 sum = Vec3::Zero();
  for (const Vec3& p : points) sum += p;
  return sum / static_cast<double>(points.size());
}

double mean_squared_spread(const std::vector<Vec3>& points, const Vec3& mean) {
  double sum = 0.0;
  for (const Vec3& p : points) sum += (p - mean).squaredNorm();
  return sum / static_cast<double>(points.size());
}

bool is_single_point(double variance, const Vec3& mean) {
  const double reference = std::max(1.0, mean.norm());
  return !(std::sqrt(variance) > kMinRelativeSpread * reference);
}

bool all_finite(const std::vector<Vec3>& points) {
  for (const Vec3& p : points) {
    if (!p.allFinite()) return false;
  }
  return true;
}

}  // namespace

// Collinear input (a straight drive) leaves the roll about the line free:
// Sigma then has rank 1 and the SVD picks one of the equally good
// rotations, deterministically. Positions, hence ATE, are unaffected.
bool positions_coincide(const std::vector<Vec3>& points) {
  if (points.empty()) return true;
  const Vec3 mean = centroid(points);
  return is_single_point(mean_squared_spread(points, mean), mean);
}

Result<Sim3> umeyama_alignment(const std::vector<Vec3>& src, const std::vector<Vec3>& dst, bool with_scale) {
  if (src.size() != dst.size()) {
    return input_error("alignment: " + std::to_string(src.size()) + " source points vs " +
                       std::to_string(dst.size()) + " target points");
  }
  if (src.size() < kMinAlignmentPoints) {
    return input_error("alignment needs at least 3 point pairs, got " + std::to_string(src.size()));
  }
  if (!all_finite(src) || !all_finite(dst)) return input_error("alignment: non-finite point");

  const Vec3 mu_src = centroid(src);
  const Vec3 mu_dst = centroid(dst);
  const double var_src = mean_squared_spread(src, mu_src);
  if (positions_coincide(src) || positions_coincide(dst)) {
    return input_error("alignment: all points coincide (fewer than 2 distinct positions)");
  }

  Mat3 sigma = Mat3::Zero();  // cross-covariance, eq. (38)
  for (std::size_t i = 0; i < src.size(); ++i) sigma += (dst[i] - mu_dst) * (src[i] - mu_src).transpose();
  sigma /= static_cast<double>(src.size());

  const Eigen::JacobiSVD<Mat3> svd(sigma, Eigen::ComputeFullU | Eigen::ComputeFullV);
  // Reflection fix, eq. (39)/(43): flip the weakest axis if U*V^T would mirror.
  Vec3 s_diag = Vec3::Ones();
  if (svd.matrixU().determinant() * svd.matrixV().determinant() < 0.0) s_diag.z() = -1.0;

  Sim3 sim;
  sim.R = svd.matrixU() * s_diag.asDiagonal() * svd.matrixV().transpose();
  sim.scale = with_scale ? svd.singularValues().dot(s_diag) / var_src : 1.0;  // eq. (42)
  sim.t = mu_dst - sim.scale * (sim.R * mu_src);                               // eq. (41)
  return sim;
}

}  // namespace uno
