// Sliding the window: dropping the oldest keyframe keeps the remaining
// geometry exactly and renumbers consistently; over a longer sequence the
// sliding adjustment keeps the drift of chained pose predictions down.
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
TEST(SlidingWindow, SlidingAdjustmentHoldsDriftDown) {
  constexpr int kKeyframes = 20;
  const test::BundleScene scene =
      test::make_bundle_scene(93, {.keyframes = kKeyframes, .landmarks = 20 * kKeyframes});
  Prng prng(94);
  std::vector<SE3> motion_noise;
  for (int k = 0; k < kKeyframes; ++k) {
    Vec6 xi;
    xi.head<3>() = 0.02 * test::unit_vector(prng);
    xi.tail<3>() = 0.5 * std::numbers::pi / 180.0 * test::unit_vector(prng);
    motion_noise.push_back(SE3::exp(xi));
  }
  auto predict = [&](int k, const SE3& T_prev_est) {
    const SE3 T_k_prev = scene.T_cam_world[at(k)] * scene.T_cam_world[at(k - 1)].inverse();
    return motion_noise[at(k)] * T_k_prev * T_prev_est;
  };

  // Chained predictions alone.
  std::vector<SE3> chained = {scene.T_cam_world[0]};
  for (int k = 1; k < kKeyframes; ++k) chained.push_back(predict(k, chained.back()));

  // Sliding window.
  auto problem = std::make_unique<BundleProblem>();
  BundleAdjuster adjuster;
  std::vector<int> problem_index(scene.landmarks.size(), -1);  // scene landmark -> window landmark
  std::vector<int> remap(kMaxWindowLandmarks);
  std::vector<SE3> estimate;  // poses as they leave the window
  int window_start = 0;
  int solves = 0, max_iterations = 0;
  for (int k = 0; k < kKeyframes; ++k) {
    if (problem->num_keyframes() == kMaxWindowKeyframes) {
      estimate.push_back(problem->keyframe(0).T_cam_world);
      const int L = problem->num_landmarks();
      problem->drop_oldest_keyframe(remap);
      for (int& idx : problem_index)
        if (idx >= 0) idx = idx < L ? remap[at(idx)] : -1;
      ++window_start;
    }
    const SE3 T_pred = k == 0 ? scene.T_cam_world[0] : predict(k, problem->keyframe(problem->num_keyframes() - 1).T_cam_world);
    const int kf = *problem->add_keyframe({.T_cam_world = T_pred});
    for (const auto& o : scene.observations)  // old landmarks seen again
      if (o.keyframe == k && problem_index[at(o.landmark)] >= 0) {
        ASSERT_TRUE(problem->add_observation(problem_index[at(o.landmark)], kf, o.xy).ok());
      }
    for (std::size_t l = 0; l < scene.landmarks.size(); ++l) {  // new landmarks, with their earlier sightings
      if (scene.landmarks[l].host != k) continue;
      const double depth_error = prng.uniform_in(0.8, 1.2);
      const Result<int> idx = problem->add_landmark({.host_keyframe = kf,
                                                     .xy_host = scene.landmarks[l].xy_host,
                                                     .inv_depth_per_m = scene.landmarks[l].inv_depth_per_m * depth_error});
      ASSERT_TRUE(idx.ok()) << idx.error().message;
      problem_index[l] = *idx;
      for (const auto& o : scene.observations)
        if (o.landmark == static_cast<int>(l) && o.keyframe >= window_start && o.keyframe < k) {
          ASSERT_TRUE(problem->add_observation(*idx, o.keyframe - window_start, o.xy).ok());
        }
    }
    if (k == 1) problem->set_scale_gauge({.distance_m = test::true_gauge_distance_m(scene)});  // metric initialisation
    if (problem->num_keyframes() < 2) continue;
    const BundleReport report = adjuster.solve(*problem);
    ASSERT_TRUE(report.ok) << report.reason;
    ++solves;
    max_iterations = std::max(max_iterations, report.iterations);
  }
  for (int k = 0; k < problem->num_keyframes(); ++k) estimate.push_back(problem->keyframe(k).T_cam_world);
  ASSERT_EQ(estimate.size(), static_cast<std::size_t>(kKeyframes));

  auto centre = [](const SE3& T) { return Vec3(T.inverse().translation()); };
  auto path_length = [&](const std::vector<SE3>& poses) {
    double s = 0.0;
    for (std::size_t k = 1; k < poses.size(); ++k) s += (centre(poses[k]) - centre(poses[k - 1])).norm();
    return s;
  };
  const double truth_length = path_length(scene.T_cam_world);
  const double ratio_window = path_length(estimate) / truth_length;
  const double ratio_chained = path_length(chained) / truth_length;
  // Monocular evaluation: RMS centre error after the best scale about the
  // (shared, exact) first centre; and the largest rotation error.
  auto aligned_rms = [&](const std::vector<SE3>& poses) {
    const Vec3 c0 = centre(poses[0]);
    double num = 0.0, den = 0.0;
    for (int k = 0; k < kKeyframes; ++k) {
      const Vec3 e = centre(poses[at(k)]) - c0, t = centre(scene.T_cam_world[at(k)]) - c0;
      num += e.dot(t);
      den += e.squaredNorm();
    }
    const double scale = num / den;
    double sum = 0.0;
    for (int k = 0; k < kKeyframes; ++k)
      sum += (scale * (centre(poses[at(k)]) - c0) - (centre(scene.T_cam_world[at(k)]) - c0)).squaredNorm();
    return std::sqrt(sum / kKeyframes);
  };
  const double ate_window = aligned_rms(estimate), ate_chained = aligned_rms(chained);
  const test::PoseError raw_window = test::max_pose_error_of(estimate, scene.T_cam_world);
  const test::PoseError raw_chained = test::max_pose_error_of(chained, scene.T_cam_world);
  std::printf("sliding window over %d keyframes (%.2f m): %d solves, <= %d iterations each\n"
              "  scale-aligned RMS centre error %.1f mm (chained predictions %.1f mm)\n"
              "  worst raw centre error %.1f mm (chained %.1f mm), worst rotation error %.3f deg (chained %.3f deg)\n"
              "  path length ratio %.4f (chained %.4f)\n",
              kKeyframes, truth_length, solves, max_iterations, 1e3 * ate_window, 1e3 * ate_chained,
              1e3 * raw_window.translation_m, 1e3 * raw_chained.translation_m, raw_window.rotation_rad * 180 / std::numbers::pi,
              raw_chained.rotation_rad * 180 / std::numbers::pi, ratio_window, ratio_chained);
  EXPECT_LT(ate_window, 0.5 * ate_chained);
  EXPECT_LT(raw_window.rotation_rad, 0.5 * raw_chained.rotation_rad);
  // Dropping (not marginalising) the leaving keyframe loses its scale
  // information: the scale random-walks by ~1 % per few metres.
  EXPECT_NEAR(ratio_window, 1.0, 0.03);
}

}  // namespace
}  // namespace uno
