// Sliding the window: dropping the oldest keyframe keeps the remaining
// geometry exactly and renumbers consistently; over a longer sequence the
// sliding adjustment keeps the drift of chained pose predictions down, and
// marginalising the leaving keyframes instead of dropping them lowers it
// further.
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <memory>
#include <vector>

#include <gtest/gtest.h>

#include "backend/bundle_adjuster.hpp"
#include "bundle_scene.hpp"

namespace uno {
namespace {

std::size_t at(int i) { return static_cast<std::size_t>(i); }

TEST(SlidingWindow, DropOldestKeepsGeometryAndRenumbers) {
  const test::BundleScene scene = test::make_bundle_scene(91);
  auto problem = std::make_unique<BundleProblem>();
  test::fill_true_problem(scene, problem.get());
  for (int i = 0; i < 3; ++i) {
    const SE3 T_j_i = scene.T_cam_world[at(i + 1)] * scene.T_cam_world[at(i)].inverse();
    ASSERT_TRUE(problem->add_relative_pose_edge({.keyframe_i = i, .keyframe_j = i + 1, .T_j_i = T_j_i}).ok());
  }
  for (int l = 0; l < problem->num_landmarks(); l += 5) {
    problem->landmark(l).prior_depth = scene.landmarks[at(l)].depth_m;  // metric (A = 1, B = 0), consistent
    problem->landmark(l).prior_weight = 1e-3;
  }

  const int L = problem->num_landmarks();
  std::vector<Vec3> p_world;
  std::vector<int> expected_survivor;
  for (int l = 0; l < L; ++l) {
    p_world.push_back(problem->landmark_point_world(l));
    int outside_kf0 = 0;
    for (int o = 0; o < problem->num_observations(); ++o)
      outside_kf0 += problem->observation(o).landmark == l && problem->observation(o).keyframe != 0;
    // Hosted by keyframe 0: one of the others becomes the anchor.
    expected_survivor.push_back(outside_kf0 >= (problem->landmark(l).host_keyframe == 0 ? 2 : 1));
  }
  const std::vector<SE3> poses = test::poses_of(*problem);
  std::vector<int> remap(at(L), -2);
  problem->drop_oldest_keyframe(remap);

  ASSERT_EQ(problem->num_keyframes(), 6);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(problem->keyframe(k).T_cam_world.matrix(), poses[at(k + 1)].matrix());
  int survivors = 0, rehosted = 0;
  for (int l = 0; l < L; ++l) {
    EXPECT_EQ(remap[at(l)] >= 0, expected_survivor[at(l)] == 1) << l;
    if (remap[at(l)] < 0) continue;
    EXPECT_EQ(remap[at(l)], survivors++);  // order kept
    const BundleLandmark& lm = problem->landmark(remap[at(l)]);
    EXPECT_LE((problem->landmark_point_world(remap[at(l)]) - p_world[at(l)]).norm(), 1e-9 * p_world[at(l)].norm());
    if (scene.landmarks[at(l)].host == 0) {
      ++rehosted;
      EXPECT_FALSE(lm.has_prior());  // the old host's depth map is gone
    }
  }
  EXPECT_GT(rehosted, 5);
  EXPECT_EQ(problem->num_landmarks(), survivors);
  std::vector<int> obs_count(at(survivors), 0);
  for (int o = 0; o < problem->num_observations(); ++o) {
    const BundleObservation& ob = problem->observation(o);
    ASSERT_GE(ob.landmark, 0);
    ASSERT_LT(ob.landmark, survivors);
    EXPECT_NE(ob.keyframe, problem->landmark(ob.landmark).host_keyframe);
    ++obs_count[at(ob.landmark)];
  }
  for (int c : obs_count) EXPECT_GE(c, 1);
  ASSERT_EQ(problem->num_edges(), 2);
  EXPECT_EQ(problem->edge(0).keyframe_i, 0);
  EXPECT_EQ(problem->edge(1).keyframe_j, 2);

  // Still a consistent window: the adjustment barely moves it.
  const BundleReport report = BundleAdjuster().solve(*problem);
  ASSERT_TRUE(report.ok);
  EXPECT_TRUE(report.converged);
  EXPECT_LT(test::max_pose_error(*problem, std::vector<SE3>(scene.T_cam_world.begin() + 1, scene.T_cam_world.end())).translation_m, 0.03);
}

// 20 keyframes, a window of 7. Each new keyframe starts from the previous
// estimate times the true motion perturbed by 2 cm / 0.5 deg (a noisy
// front-end); without the adjustment these errors chain.
constexpr int kDriftKeyframes = 20;

struct SlidingRun {
  std::vector<SE3> estimate;  // poses as they leave the window, then the last window
  int solves = 0;
  int max_iterations = 0;
};

// The keyframes leaving the window with the landmarks they host: the terms
// a marginalisation folds into the prior (sightings in keyframe 0 of
// landmarks hosted later leave with it, as when dropping).
void marginalise_oldest(const BundleProblem& window, BundleAdjuster& adjuster, MarginalPrior* prior) {
  auto leaving = std::make_unique<BundleProblem>();
  for (int k = 0; k < window.num_keyframes(); ++k) {
    ASSERT_TRUE(leaving->add_keyframe({.T_cam_world = window.keyframe(k).T_cam_world}).ok());
  }
  std::vector<int> index(at(window.num_landmarks()), -1);
  for (int l = 0; l < window.num_landmarks(); ++l)
    if (window.landmark(l).host_keyframe == 0) index[at(l)] = *leaving->add_landmark(window.landmark(l));
  for (int o = 0; o < window.num_observations(); ++o) {
    const BundleObservation& ob = window.observation(o);
    if (index[at(ob.landmark)] >= 0) {
      ASSERT_TRUE(leaving->add_observation(index[at(ob.landmark)], ob.keyframe, ob.xy).ok());
    }
  }
  leaving->marginal_prior() = window.marginal_prior();
  leaving->set_scale_gauge({.keyframe_a = -1});
  if (!adjuster.marginalize_first_keyframe(*leaving, prior)) return;
  for (int b = 0; b < prior->num_blocks; ++b) prior->keyframe[at(b)] = b;  // keyframe b + 1 before the slide
}

// A 20-keyframe scene through a 7-keyframe window: each keyframe enters at
// a noisy chained prediction, the oldest leaves when the window is full
// (dropped, or marginalised into a prior on the rest).
SlidingRun run_sliding(const test::BundleScene& scene, const std::vector<SE3>& motion_noise, bool marginalise,
                       std::uint64_t depth_seed) {
  auto predict = [&](int k, const SE3& T_prev_est) {
    const SE3 T_k_prev = scene.T_cam_world[at(k)] * scene.T_cam_world[at(k - 1)].inverse();
    return motion_noise[at(k)] * T_k_prev * T_prev_est;
  };
  Prng prng(depth_seed);
  SlidingRun run;
  auto problem = std::make_unique<BundleProblem>();
  auto prior = std::make_unique<MarginalPrior>();
  BundleAdjuster adjuster;
  std::vector<int> problem_index(scene.landmarks.size(), -1);  // scene landmark -> window landmark
  std::vector<int> remap(kMaxWindowLandmarks);
  std::vector<SE3>& estimate = run.estimate;
  int window_start = 0;
  for (int k = 0; k < kDriftKeyframes; ++k) {
    if (problem->num_keyframes() == kMaxWindowKeyframes) {
      estimate.push_back(problem->keyframe(0).T_cam_world);
      if (marginalise) marginalise_oldest(*problem, adjuster, prior.get());
      const int L = problem->num_landmarks();
      problem->drop_oldest_keyframe(remap);
      if (marginalise) problem->marginal_prior() = *prior;
      for (int& idx : problem_index)
        if (idx >= 0) idx = idx < L ? remap[at(idx)] : -1;
      ++window_start;
    }
    const SE3 T_pred = k == 0 ? scene.T_cam_world[0] : predict(k, problem->keyframe(problem->num_keyframes() - 1).T_cam_world);
    const int kf = *problem->add_keyframe({.T_cam_world = T_pred});
    for (const auto& o : scene.observations)  // old landmarks seen again
      if (o.keyframe == k && problem_index[at(o.landmark)] >= 0) {
        EXPECT_TRUE(problem->add_observation(problem_index[at(o.landmark)], kf, o.xy).ok());
      }
    for (std::size_t l = 0; l < scene.landmarks.size(); ++l) {  // new landmarks, with their earlier sightings
      if (scene.landmarks[l].host != k) continue;
      const double depth_error = prng.uniform_in(0.8, 1.2);
      const Result<int> idx = problem->add_landmark({.host_keyframe = kf,
                                                     .xy_host = scene.landmarks[l].xy_host,
                                                     .inv_depth_per_m = scene.landmarks[l].inv_depth_per_m * depth_error});
      EXPECT_TRUE(idx.ok()) << idx.error().message;
      problem_index[l] = *idx;
      for (const auto& o : scene.observations)
        if (o.landmark == static_cast<int>(l) && o.keyframe >= window_start && o.keyframe < k) {
          EXPECT_TRUE(problem->add_observation(*idx, o.keyframe - window_start, o.xy).ok());
        }
    }
    if (k == 1) problem->set_scale_gauge({.distance_m = test::true_gauge_distance_m(scene)});  // metric initialisation
    if (problem->num_keyframes() < 2) continue;
    const BundleReport report = adjuster.solve(*problem);
    EXPECT_TRUE(report.ok) << report.reason;
    ++run.solves;
    run.max_iterations = std::max(run.max_iterations, report.iterations);
  }
  for (int k = 0; k < problem->num_keyframes(); ++k) estimate.push_back(problem->keyframe(k).T_cam_world);
  return run;
}

// Monocular evaluation of keyframe poses against the truth.
struct DriftFigures {
  double ate_m;              // RMS centre error after the best scale about the (shared, exact) first centre
  double path_ratio;         // estimated / true path length
  test::PoseError raw;       // worst raw pose error
};

DriftFigures drift_of(const std::vector<SE3>& poses, const test::BundleScene& scene) {
  auto centre = [](const SE3& T) { return Vec3(T.inverse().translation()); };
  auto path_length = [&](const std::vector<SE3>& v) {
    double s = 0.0;
    for (std::size_t k = 1; k < v.size(); ++k) s += (centre(v[k]) - centre(v[k - 1])).norm();
    return s;
  };
  const Vec3 c0 = centre(poses[0]);
  double num = 0.0, den = 0.0;
  for (int k = 0; k < kDriftKeyframes; ++k) {
    const Vec3 e = centre(poses[at(k)]) - c0, t = centre(scene.T_cam_world[at(k)]) - c0;
    num += e.dot(t);
    den += e.squaredNorm();
  }
  const double scale = num / den;
  double sum = 0.0;
  for (int k = 0; k < kDriftKeyframes; ++k)
    sum += (scale * (centre(poses[at(k)]) - c0) - (centre(scene.T_cam_world[at(k)]) - c0)).squaredNorm();
  return {std::sqrt(sum / kDriftKeyframes), path_length(poses) / path_length(scene.T_cam_world),
          test::max_pose_error_of(poses, scene.T_cam_world)};
}

struct DriftScene {
  test::BundleScene scene;
  std::vector<SE3> motion_noise;  // per keyframe: 2 cm / 0.5 deg
  std::vector<SE3> chained;       // predictions chained from the first pose, no window
};

DriftScene make_drift_scene(std::uint64_t seed) {
  DriftScene d{test::make_bundle_scene(seed, {.keyframes = kDriftKeyframes, .landmarks = 20 * kDriftKeyframes}), {}, {}};
  Prng prng(seed + 1);
  for (int k = 0; k < kDriftKeyframes; ++k) {
    Vec6 xi;
    xi.head<3>() = 0.02 * test::unit_vector(prng);
    xi.tail<3>() = 0.5 * std::numbers::pi / 180.0 * test::unit_vector(prng);
    d.motion_noise.push_back(SE3::exp(xi));
  }
  d.chained = {d.scene.T_cam_world[0]};
  for (int k = 1; k < kDriftKeyframes; ++k) {
    const SE3 T_k_prev = d.scene.T_cam_world[at(k)] * d.scene.T_cam_world[at(k - 1)].inverse();
    d.chained.push_back(d.motion_noise[at(k)] * T_k_prev * d.chained.back());
  }
  return d;
}

void print_drift(const char* label, const SlidingRun& run, const DriftFigures& f) {
  std::printf("  %s: %d solves (<= %d iterations), scale-aligned RMS centre error %.1f mm, worst raw %.1f mm / %.3f deg, "
              "path length ratio %.4f\n",
              label, run.solves, run.max_iterations, 1e3 * f.ate_m, 1e3 * f.raw.translation_m,
              f.raw.rotation_rad * 180 / std::numbers::pi, f.path_ratio);
}

TEST(SlidingWindow, SlidingAdjustmentHoldsDriftDown) {
  const DriftScene d = make_drift_scene(93);
  const SlidingRun run = run_sliding(d.scene, d.motion_noise, /*marginalise=*/false, 94);
  ASSERT_EQ(run.estimate.size(), static_cast<std::size_t>(kDriftKeyframes));
  const DriftFigures window = drift_of(run.estimate, d.scene), chained = drift_of(d.chained, d.scene);
  std::printf("sliding window over %d keyframes, leaving keyframes dropped; chained predictions: RMS %.1f mm, worst "
              "rotation %.3f deg, path ratio %.4f\n",
              kDriftKeyframes, 1e3 * chained.ate_m, chained.raw.rotation_rad * 180 / std::numbers::pi, chained.path_ratio);
  print_drift("dropped", run, window);
  EXPECT_LT(window.ate_m, 0.5 * chained.ate_m);
  EXPECT_LT(window.raw.rotation_rad, 0.5 * chained.raw.rotation_rad);
  // Dropping (not marginalising) the leaving keyframe loses its scale
  // information: the scale random-walks by ~1 % per few metres.
  EXPECT_NEAR(window.path_ratio, 1.0, 0.03);
}

// Marginalising instead of dropping: the leaving keyframes' information
// stays as a prior on the rest, over several scenes.
TEST(SlidingWindow, MarginalisingTheLeavingKeyframesHoldsTheDriftLower) {
  double ate_dropped_m = 0.0, ate_marginalised_m = 0.0, scale_dropped = 0.0, scale_marginalised = 0.0;
  for (std::uint64_t seed : {93u, 95u, 97u, 99u}) {
    const DriftScene d = make_drift_scene(seed);
    const SlidingRun dropped = run_sliding(d.scene, d.motion_noise, /*marginalise=*/false, seed + 1);
    const SlidingRun marginalised = run_sliding(d.scene, d.motion_noise, /*marginalise=*/true, seed + 1);
    ASSERT_EQ(marginalised.estimate.size(), static_cast<std::size_t>(kDriftKeyframes));
    const DriftFigures fd = drift_of(dropped.estimate, d.scene), fm = drift_of(marginalised.estimate, d.scene);
    std::printf("scene %llu:\n", static_cast<unsigned long long>(seed));
    print_drift("dropped     ", dropped, fd);
    print_drift("marginalised", marginalised, fm);
    EXPECT_LT(fm.ate_m, 1.05 * fd.ate_m) << seed;  // never clearly worse
    ate_dropped_m += fd.ate_m;
    ate_marginalised_m += fm.ate_m;
    scale_dropped += std::abs(fd.path_ratio - 1.0);
    scale_marginalised += std::abs(fm.path_ratio - 1.0);
  }
  // Measured: 31.9 -> 24.6 mm summed over the four scenes; path length off
  // by 4.5 % -> 3.1 % summed.
  EXPECT_LT(ate_marginalised_m, 0.85 * ate_dropped_m);
  EXPECT_LT(scale_marginalised, scale_dropped);
}

}  // namespace
}  // namespace uno
