// Synthetic sliding windows for the back-end tests and benchmark: K
// keyframes moving forward and sideways with small rotations, landmarks
// hosted by a keyframe at 3-10 m, observed in every other keyframe that sees
// them, with Gaussian noise on the bearings (host and targets) from a seeded
// uno::Prng. Also the initial guesses the tests start from.
#pragma once

#include <cmath>
#include <cstdlib>
#include <numbers>
#include <vector>

#include "backend/bundle_problem.hpp"
#include "core/det_math.hpp"
#include "core/prng.hpp"
#include "support/random_draws.hpp"
#include "uno/se3.hpp"

namespace uno::test {

constexpr double kBundleFocal_px = 500.0;
constexpr double kBundleHalfFov_norm = 0.6;

inline Vec3 unit_vector(Prng& prng) {
  for (;;) {
    const Vec3 v = uniform_vec3(prng, -1.0, 1.0);
    if (v.squaredNorm() > 1e-4 && v.squaredNorm() <= 1.0) return v.normalized();
  }
}

struct BundleSceneSpec {
  int keyframes = 7;
  int landmarks = 150;
  double noise_px = 0.5;
  double depth_min_m = 3.0;
  double depth_max_m = 10.0;
  double step_m = 0.25;  // keyframe spacing
};

struct BundleScene {
  std::vector<SE3> T_cam_world;  // truth
  struct Landmark {
    int host;
    Vec2 xy_host;            // noisy bearing
    double inv_depth_per_m;  // truth (of the noise-free point)
    double depth_m;          // truth, along the host's optical axis
  };
  std::vector<Landmark> landmarks;
  struct Observation {
    int landmark, keyframe;
    Vec2 xy;  // noisy
  };
  std::vector<Observation> observations;
  double noise_norm = 0.0;
};

inline BundleScene make_bundle_scene(std::uint64_t seed, const BundleSceneSpec& spec = {}) {
  Prng prng(seed);
  BundleScene scene;
  scene.noise_norm = spec.noise_px / kBundleFocal_px;
  for (int k = 0; k < spec.keyframes; ++k) {
    const Vec3 c_world(spec.step_m * 0.8 * k, 0.05 * det_sin(0.9 * k), spec.step_m * 0.6 * k);
    const Mat3 R_world_cam = so3_exp(Vec3(0.01 * k, 0.03 * k, -0.005 * k));
    scene.T_cam_world.push_back(SE3(R_world_cam, c_world).inverse());
  }
  while (static_cast<int>(scene.landmarks.size()) < spec.landmarks) {
    const int host = static_cast<int>(prng.uniform(static_cast<std::uint32_t>(spec.keyframes)));
    const double x_true = prng.uniform_in(-0.5, 0.5);
    const Vec2 xy_true(x_true, prng.uniform_in(-0.4, 0.4));
    const double depth_m = prng.uniform_in(spec.depth_min_m, spec.depth_max_m);
    const Vec3 p_world = scene.T_cam_world[static_cast<std::size_t>(host)].inverse() *
                         (depth_m * Vec3(xy_true.x(), xy_true.y(), 1.0));
    std::vector<BundleScene::Observation> seen;
    for (int k = 0; k < spec.keyframes; ++k) {
      if (k == host) continue;
      const Vec3 p_cam = scene.T_cam_world[static_cast<std::size_t>(k)] * p_world;
      if (p_cam.z() < 0.5) continue;
      const Vec2 xy = p_cam.head<2>() / p_cam.z();
      if (std::abs(xy.x()) > kBundleHalfFov_norm || std::abs(xy.y()) > kBundleHalfFov_norm) continue;
      seen.push_back({static_cast<int>(scene.landmarks.size()), k,
                      xy + scene.noise_norm * gaussian_vec2(prng)});
    }
    if (seen.size() < 2) continue;
    scene.landmarks.push_back({host, xy_true + scene.noise_norm * gaussian_vec2(prng), 1.0 / depth_m, depth_m});
    scene.observations.insert(scene.observations.end(), seen.begin(), seen.end());
  }
  return scene;
}

// The true distance between the centres of keyframes 0 and 1: the scale
// gauge the tests hold (a metric source would provide it in the pipeline).
inline double true_gauge_distance_m(const BundleScene& scene) {
  return (scene.T_cam_world[1].inverse().translation() - scene.T_cam_world[0].inverse().translation()).norm();
}

// Pose perturbation: every keyframe but 0 moved by translation_m in a random
// direction and rotated by rotation_rad about a random axis (left, on
// T_cam_world); inverse depths scaled by 1 +- depth_ratio.
struct Perturbation {
  double translation_m = 0.05;
  double rotation_rad = 2.0 * std::numbers::pi / 180.0;
  double depth_ratio = 0.2;
};

inline void fill_problem(const BundleScene& scene, const std::vector<SE3>& T_cam_world,
                         const std::vector<double>& inv_depth_per_m, BundleProblem* problem) {
  problem->clear();
  for (const SE3& T : T_cam_world)
    if (!problem->add_keyframe({.T_cam_world = T}).ok()) std::abort();
  for (std::size_t l = 0; l < scene.landmarks.size(); ++l)
    if (!problem->add_landmark({.host_keyframe = scene.landmarks[l].host,
                                .xy_host = scene.landmarks[l].xy_host,
                                .inv_depth_per_m = inv_depth_per_m[l]})
             .ok())
      std::abort();
  for (const BundleScene::Observation& o : scene.observations)
    if (!problem->add_observation(o.landmark, o.keyframe, o.xy).ok()) std::abort();
  problem->set_scale_gauge({.keyframe_a = 0, .keyframe_b = 1, .distance_m = true_gauge_distance_m(scene)});
}

inline std::vector<double> true_inv_depths(const BundleScene& scene) {
  std::vector<double> v;
  for (const auto& lm : scene.landmarks) v.push_back(lm.inv_depth_per_m);
  return v;
}

inline void fill_true_problem(const BundleScene& scene, BundleProblem* problem) {
  fill_problem(scene, scene.T_cam_world, true_inv_depths(scene), problem);
}

inline void fill_perturbed_problem(const BundleScene& scene, std::uint64_t seed, const Perturbation& perturbation,
                                   BundleProblem* problem) {
  Prng prng(seed);
  std::vector<SE3> poses = scene.T_cam_world;
  for (std::size_t k = 1; k < poses.size(); ++k) {
    Vec6 xi;
    xi.head<3>() = perturbation.translation_m * unit_vector(prng);
    xi.tail<3>() = perturbation.rotation_rad * unit_vector(prng);
    poses[k] = SE3::exp(xi) * poses[k];
  }
  std::vector<double> inv_depth = true_inv_depths(scene);
  for (double& d : inv_depth) d *= prng.uniform01() < 0.5 ? 1.0 - perturbation.depth_ratio : 1.0 + perturbation.depth_ratio;
  fill_problem(scene, poses, inv_depth, problem);
}

// Largest camera-centre distance (m) and rotation angle (rad) between two windows.
struct PoseError {
  double translation_m = 0.0;
  double rotation_rad = 0.0;
};

inline PoseError max_pose_error(const BundleProblem& problem, const std::vector<SE3>& T_cam_world) {
  PoseError e;
  for (int k = 0; k < problem.num_keyframes(); ++k) {
    const SE3& a = problem.keyframe(k).T_cam_world;
    const SE3& b = T_cam_world[static_cast<std::size_t>(k)];
    e.translation_m = std::max(e.translation_m, (a.inverse().translation() - b.inverse().translation()).norm());
    e.rotation_rad = std::max(e.rotation_rad, rotation_angle_rad(a.rotation().transpose() * b.rotation()));
  }
  return e;
}

inline PoseError max_pose_error_of(const std::vector<SE3>& a_poses, const std::vector<SE3>& b_poses) {
  PoseError e;
  for (std::size_t k = 0; k < a_poses.size(); ++k) {
    const SE3& a = a_poses[k];
    const SE3& b = b_poses[k];
    e.translation_m = std::max(e.translation_m, (a.inverse().translation() - b.inverse().translation()).norm());
    e.rotation_rad = std::max(e.rotation_rad, rotation_angle_rad(a.rotation().transpose() * b.rotation()));
  }
  return e;
}

inline std::vector<SE3> poses_of(const BundleProblem& problem) {
  std::vector<SE3> v;
  for (int k = 0; k < problem.num_keyframes(); ++k) v.push_back(problem.keyframe(k).T_cam_world);
  return v;
}

}  // namespace uno::test
