#include "pose/point_set_geometry.hpp"

#include <Eigen/Eigenvalues>

namespace uno {
namespace {

bool selected(std::span<const std::uint8_t> mask, std::size_t i) { return mask.empty() || mask[i] != 0; }

}  // namespace

bool points_collinear(std::span<const Vec3> points, std::span<const std::uint8_t> mask) {
  Vec3 mean = Vec3::Zero();
  int n = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!selected(mask, i)) continue;
    mean += points[i];
    ++n;
  }
  if (n < 3) return true;
  mean /= n;
  // Centred second pass: the scatter of far-away points is not swamped by their mean.
  Mat3 scatter = Mat3::Zero();
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!selected(mask, i)) continue;
    const Vec3 d = points[i] - mean;
    scatter += d * d.transpose();
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> eig(scatter, Eigen::EigenvaluesOnly);
  const Vec3& lambda = eig.eigenvalues();  // ascending
  if (!(lambda(2) > 0.0)) return true;
  return !(lambda(1) > kMinLateralSpreadRatio * kMinLateralSpreadRatio * lambda(2));
}

}  // namespace uno
