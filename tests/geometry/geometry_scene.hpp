// Synthetic two-view correspondences for the geometry tests: a known
// relative pose, points in a volume or on a plane, Gaussian pixel noise and
// gross outliers, all drawn from uno's portable PRNG (same scene everywhere).
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "core/prng.hpp"
#include "geometry/essential.hpp"
#include "uno/se3.hpp"
#include "support/random_draws.hpp"

namespace uno::test {

struct SceneSpec {
  int points = 300;
  double outlier_fraction = 0.0;
  double noise_px = 0.0;
  double focal_px = 500.0;
  double half_width_norm = 0.6;  // |x|, |y| <= this in both images (~62 deg field of view)
  double depth_min_m = 4.0;
  double depth_max_m = 12.0;
  bool planar = false;            // points on n_ref^T X_ref = plane_distance_m instead of a volume
  double off_plane_fraction = 0;  // with planar: this share of the points still comes from the volume
  Vec3 plane_normal_ref = Vec3::UnitZ();
  double plane_distance_m = 6.0;
  Mat3 R_cur_ref = Mat3::Identity();
  Vec3 t_cur_ref = Vec3::Zero();
  std::uint64_t seed = 1;
};

struct Scene {
  std::vector<Vec2> xy_ref, xy_cur;
  std::vector<std::uint8_t> is_inlier;  // 1: a true (possibly noisy) correspondence
  Mat3 R_cur_ref;
  Vec3 t_cur_ref;
  int true_inliers() const {
    int n = 0;
    for (auto v : is_inlier) n += v;
    return n;
  }
};

class SceneRng {
 public:
  explicit SceneRng(std::uint64_t seed) : prng_(seed) {}
  double uniform(double lo, double hi) { return prng_.uniform_in(lo, hi); }
  double gaussian() { return prng_.gaussian(); }
  // Vectors in a fixed draw order (support/random_draws.hpp says why).
  Vec2 uniform2(double lo, double hi) { return uniform_vec2(prng_, lo, hi); }
  Vec2 gaussian2() { return gaussian_vec2(prng_); }
  Vec3 uniform3(const Vec3& lo, const Vec3& hi) { return uniform_vec3(prng_, lo, hi); }
  Vec3 unit_vector() { return gaussian_vec3(prng_).normalized(); }
  Mat3 rotation(double max_angle_rad) {
    const Vec3 axis = unit_vector();
    return so3_exp(axis * uniform(0.0, max_angle_rad));
  }

 private:
  Prng prng_;
};

inline Scene make_scene(const SceneSpec& spec) {
  SceneRng rng(spec.seed);
  Scene scene;
  scene.R_cur_ref = spec.R_cur_ref;
  scene.t_cur_ref = spec.t_cur_ref;
  const double w = spec.half_width_norm;
  const double sigma = spec.noise_px / spec.focal_px;
  const int n_outliers = static_cast<int>(std::lround(spec.outlier_fraction * spec.points));
  auto in_view = [w](const Vec3& X) {
    return X.z() > 0.1 && std::abs(X.x() / X.z()) <= w && std::abs(X.y() / X.z()) <= w;
  };
  while (static_cast<int>(scene.xy_ref.size()) < spec.points) {
    const Vec3 ray = rng.uniform2(-w, w).homogeneous();
    double depth = rng.uniform(spec.depth_min_m, spec.depth_max_m);
    const bool on_plane = spec.planar && rng.uniform(0.0, 1.0) >= spec.off_plane_fraction;
    if (on_plane) {
      const double denom = spec.plane_normal_ref.dot(ray);
      if (denom <= 1e-3) continue;
      depth = spec.plane_distance_m / denom;
      if (depth < 0.5) continue;
    }
    const Vec3 X_ref = depth * ray;
    const Vec3 X_cur = spec.R_cur_ref * X_ref + spec.t_cur_ref;
    if (!in_view(X_cur)) continue;
    Vec2 ref = X_ref.hnormalized() + sigma * rng.gaussian2();
    Vec2 cur = X_cur.hnormalized() + sigma * rng.gaussian2();
    scene.xy_ref.push_back(ref);
    scene.xy_cur.push_back(cur);
    scene.is_inlier.push_back(1);
  }
  // Outliers: the current point replaced by a random one far (> 10 px)
  // from where the true motion or a pure rotation would put it. A point at
  // the epipole fits every epipolar line, so it cannot be made an outlier:
  // such a point is skipped for the next one.
  constexpr int kTriesPerPoint = 1000;
  const Mat3 E = hat(spec.t_cur_ref) * spec.R_cur_ref;
  const double min_error = 10.0 / spec.focal_px;
  for (int k = 0; k < n_outliers; ++k) {
    for (int i = static_cast<int>(static_cast<double>(k) * spec.points / n_outliers); i < spec.points; ++i) {
      if (scene.is_inlier[i] == 0) continue;
      const Vec3 xr(scene.xy_ref[i].x(), scene.xy_ref[i].y(), 1.0);
      bool placed = false;
      for (int attempt = 0; attempt < kTriesPerPoint && !placed; ++attempt) {
        const Vec2 cur = rng.uniform2(-w, w);
        const Vec3 xc(cur.x(), cur.y(), 1.0);
        const bool far_from_epipolar =
            spec.t_cur_ref.norm() == 0 || essential_sampson_sq(E, xr, xc) > min_error * min_error;
        const bool far_from_rotation = ((spec.R_cur_ref * xr).hnormalized() - cur).norm() > min_error;
        if (far_from_epipolar && far_from_rotation) {
          scene.xy_cur[i] = cur;
          scene.is_inlier[i] = 0;
          placed = true;
        }
      }
      if (placed) break;
    }
  }
  return scene;
}

inline double rotation_error_deg(const Mat3& R_est, const Mat3& R_true) {
  return so3_log(R_est * R_true.transpose()).norm() * 180.0 / std::numbers::pi;
}

inline double direction_error_deg(const Vec3& a, const Vec3& b) {
  return std::atan2(a.normalized().cross(b.normalized()).norm(), a.normalized().dot(b.normalized())) * 180.0 /
         std::numbers::pi;
}

}  // namespace uno::test
