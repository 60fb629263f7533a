#include "vo/ground_plane.hpp"

#include <cmath>
#include <limits>

#include <Eigen/Eigenvalues>

#include "core/prng.hpp"

namespace uno {
namespace {

// cos(20 degrees): a plane's normal may tilt this far from the camera's down axis.
constexpr double kMinNormalDownCos = 0.9396926207859084;

struct Plane {
  Vec3 n_down = Vec3::UnitY();  // unit normal, pointing away from the camera (down)
  double height = 0.0;          // n . p of the points on the plane: the camera's height
};

// The plane through three points, oriented down; false when degenerate
// or too steep to be the ground.
bool plane_through(const Vec3& a, const Vec3& b, const Vec3& c, Plane* plane) {
  Vec3 n = (b - a).cross(c - a);
  const double norm = n.norm();
  if (!(norm > 0.0)) return false;
  n /= norm;
  if (n.y() < 0.0) n = -n;
  if (n.y() < kMinNormalDownCos) return false;
  plane->n_down = n;
  plane->height = n.dot(a);
  return plane->height > 0.0;
}

int count_inliers(const std::vector<Vec3>& points, const Plane& plane) {
  const double tolerance = GroundPlane::kInlierRelative * plane.height;
  int inliers = 0;
  for (const Vec3& p : points) inliers += std::abs(plane.n_down.dot(p) - plane.height) < tolerance ? 1 : 0;
  return inliers;
}

// Least squares on the inliers: the normal is the direction of least
// spread about their centroid.
Plane refine(const std::vector<Vec3>& points, const Plane& plane) {
  const double tolerance = GroundPlane::kInlierRelative * plane.height;
  Vec3 centroid = Vec3::Zero();
  int n = 0;
  for (const Vec3& p : points) {
    if (std::abs(plane.n_down.dot(p) - plane.height) >= tolerance) continue;
    centroid += p;
    ++n;
  }
  centroid /= static_cast<double>(n);
  Mat3 scatter = Mat3::Zero();
  for (const Vec3& p : points) {
    if (std::abs(plane.n_down.dot(p) - plane.height) >= tolerance) continue;
    scatter += (p - centroid) * (p - centroid).transpose();
  }
  Eigen::SelfAdjointEigenSolver<Mat3> solver;
  solver.computeDirect(scatter);
  Plane refined;
  refined.n_down = solver.eigenvectors().col(0);
  if (refined.n_down.y() < 0.0) refined.n_down = -refined.n_down;
  refined.height = refined.n_down.dot(centroid);
  return refined.n_down.y() >= kMinNormalDownCos && refined.height > 0.0 ? refined : plane;
}

}  // namespace

double GroundPlane::camera_height(const TrackSet& tracks, const SE3& T_world_cam, std::uint64_t seed) {
  constexpr double kNone = std::numeric_limits<double>::quiet_NaN();
  points_.clear();
  const SE3 T_cam_world = T_world_cam.inverse();
  for (int i = 0; i < tracks.size() && points_.size() < points_.capacity(); ++i) {
    if (!tracks.has_point(i)) continue;
    const Vec3 p = T_cam_world * tracks.p_world(i);
    if (p.z() <= 0.0 || p.y() < kMinBelowHorizon * p.z() || std::abs(p.x()) > kMaxLateralPerHeight * p.y()) continue;
    points_.push_back(p);
  }
  const auto count = static_cast<std::uint32_t>(points_.size());
  if (count < static_cast<std::uint32_t>(kMinPoints)) return kNone;
  Prng rng(seed);
  Plane best;
  int best_inliers = 0;
  for (int it = 0; it < kIterations; ++it) {
    Plane plane;
    if (!plane_through(points_[rng.uniform(count)], points_[rng.uniform(count)], points_[rng.uniform(count)], &plane)) {
      continue;
    }
    const int inliers = count_inliers(points_, plane);
    if (inliers > best_inliers) {
      best = plane;
      best_inliers = inliers;
    }
  }
  if (best_inliers < kMinPoints) return kNone;
  return refine(points_, best).height;
}

}  // namespace uno
