// Synthetic absolute-pose scenes for the pose tests and benchmarks: a camera
// looking at points a few metres away, observed with Gaussian pixel noise
// and a share of gross outliers, all drawn from a seeded uno::Prng.
#pragma once

#include <cmath>
#include <cstdint>
#include <numbers>
#include <vector>

#include "core/prng.hpp"
#include "uno/se3.hpp"
#include "support/random_draws.hpp"

namespace uno::test {

constexpr double kSceneFocal_px = 500.0;
constexpr double kSceneHalfFov_norm = 0.6;  // default image half-width, normalised (~600 px, 62 deg)

struct SceneSpec {
  int n_points = 200;
  double noise_px = 0.0;       // sigma of the Gaussian pixel noise
  double outlier_ratio = 0.0;  // share of observations replaced by random image points
  double depth_min_m = 4.0;
  double depth_max_m = 6.0;
  double half_fov_norm = kSceneHalfFov_norm;  // points and outliers span [-h, h]^2
};

struct PnpScene {
  SE3 T_cam_world;
  std::vector<Vec3> p_world;
  std::vector<Vec2> xy;               // observed normalised points
  std::vector<std::uint8_t> outlier;  // 1 where xy is a gross outlier
};


inline Vec3 random_unit_vector(Prng& prng) {
  for (;;) {
    const Vec3 v = uniform_vec3(prng, -1.0, 1.0);
    const double n2 = v.squaredNorm();
    if (n2 > 1e-4 && n2 <= 1.0) return v / std::sqrt(n2);
  }
}

// Any orientation, camera centre within a few metres of the origin.
inline SE3 random_pose(Prng& prng) {
  const Vec3 axis = random_unit_vector(prng);
  const Mat3 R_world_cam = so3_exp(axis * prng.uniform_in(0.0, std::numbers::pi));
  const Vec3 c_world = uniform_vec3(prng, -3.0, 3.0);
  return SE3(R_world_cam, c_world).inverse();
}

inline Vec3 random_point_in_view(Prng& prng, const SE3& T_world_cam, double depth_min_m, double depth_max_m,
                                 double half_fov_norm = kSceneHalfFov_norm) {
  const double depth = prng.uniform_in(depth_min_m, depth_max_m);
  const Vec2 xy = uniform_vec2(prng, -half_fov_norm, half_fov_norm);
  const Vec3 p_cam(xy.x() * depth, xy.y() * depth, depth);
  return T_world_cam * p_cam;
}

inline PnpScene make_scene(std::uint64_t seed, const SceneSpec& spec) {
  Prng prng(seed);
  PnpScene scene;
  scene.T_cam_world = random_pose(prng);
  const SE3 T_world_cam = scene.T_cam_world.inverse();
  const int n_outliers = static_cast<int>(std::lround(spec.outlier_ratio * spec.n_points));
  const double sigma_norm = spec.noise_px / kSceneFocal_px;
  for (int i = 0; i < spec.n_points; ++i) {
    const Vec3 p_world = random_point_in_view(prng, T_world_cam, spec.depth_min_m, spec.depth_max_m, spec.half_fov_norm);
    const Vec3 p_cam = scene.T_cam_world * p_world;
    Vec2 xy = p_cam.head<2>() / p_cam.z() + sigma_norm * gaussian_vec2(prng);
    // Outliers are spread through the point list, not bunched at its start.
    const bool outlier = (i * n_outliers) / spec.n_points != ((i + 1) * n_outliers) / spec.n_points;
    if (outlier) {
      xy = uniform_vec2(prng, -spec.half_fov_norm, spec.half_fov_norm);
    }
    scene.p_world.push_back(p_world);
    scene.xy.push_back(xy);
    scene.outlier.push_back(outlier ? 1 : 0);
  }
  return scene;
}

// Distance between camera centres (m) and rotation angle (deg) of two poses.
inline double centre_error_m(const SE3& a_cam_world, const SE3& b_cam_world) {
  return (a_cam_world.inverse().translation() - b_cam_world.inverse().translation()).norm();
}
inline double rotation_error_deg(const SE3& a_cam_world, const SE3& b_cam_world) {
  return rotation_angle_rad(a_cam_world.rotation() * b_cam_world.rotation().transpose()) * 180.0 / std::numbers::pi;
}

}  // namespace uno::test
