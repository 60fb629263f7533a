// Marginalising a keyframe: the Schur prior it leaves keeps its information,
// so the window without it has the full window's optimum; dropping it moves
// that optimum. Plus: no heap use with a prior, and bad priors are refused.
#include <array>
#include <memory>
#include <vector>

#include <Eigen/Eigenvalues>
#include <gtest/gtest.h>

#include "support/allocation_counter.hpp"
#include "backend/bundle_adjuster.hpp"
#include "bundle_scene.hpp"

namespace uno {
namespace {

using test::BundleScene;

std::size_t at(int i) { return static_cast<std::size_t>(i); }

constexpr int kLeaving = 0;  // the scene keyframe that is marginalised

BundleAdjusterOptions tight_options() {
  BundleAdjusterOptions o;
  o.max_iterations = 100;
  o.function_tolerance = 1e-15;
  return o;
}

// A problem over some scene keyframes (problem keyframe i = scene
// keyframe order[i]) with the landmarks keep(host) accepts, at the given
// poses (by scene keyframe) and inverse depths (by scene landmark).
// Sightings in the leaving keyframe of landmarks hosted elsewhere are left
// out of every problem, so that the leaving keyframe's terms are exactly
// those of the landmarks it hosts.
template <typename Keep>
void fill(const BundleScene& scene, const std::vector<int>& order, const std::vector<SE3>& T_cam_world,
          const std::vector<double>& inv_depth_per_m, Keep keep, BundleProblem* problem) {
  problem->clear();
  std::vector<int> index(scene.T_cam_world.size(), -1);
  for (std::size_t i = 0; i < order.size(); ++i) {
    index[at(order[i])] = static_cast<int>(i);
    ASSERT_TRUE(problem->add_keyframe({.T_cam_world = T_cam_world[at(order[i])]}).ok());
  }
  std::vector<int> landmark(scene.landmarks.size(), -1);
  for (std::size_t l = 0; l < scene.landmarks.size(); ++l) {
    const int host = scene.landmarks[l].host;
    if (!keep(host) || index[at(host)] < 0) continue;
    const Result<int> added = problem->add_landmark({.host_keyframe = index[at(host)],
                                                     .xy_host = scene.landmarks[l].xy_host,
                                                     .inv_depth_per_m = inv_depth_per_m[l]});
    ASSERT_TRUE(added.ok());
    landmark[l] = *added;
  }
  for (const BundleScene::Observation& o : scene.observations) {
    const int host = scene.landmarks[at(o.landmark)].host;
    if (landmark[at(o.landmark)] < 0 || index[at(o.keyframe)] < 0) continue;
    if (o.keyframe == kLeaving && host != kLeaving) continue;
    ASSERT_TRUE(problem->add_observation(landmark[at(o.landmark)], index[at(o.keyframe)], o.xy).ok());
  }
  problem->set_scale_gauge({.keyframe_a = -1});  // the gauge is held by fixed poses
}

std::vector<double> inv_depths_of(const BundleScene& scene, const BundleProblem& problem, auto keep) {
  std::vector<double> v(scene.landmarks.size(), 0.0);
  int l = 0;
  for (std::size_t s = 0; s < scene.landmarks.size(); ++s)
    if (keep(scene.landmarks[s].host)) v[s] = problem.landmark(l++).inv_depth_per_m;
  return v;
}

struct Windows {
  std::vector<SE3> optimum;           // every scene keyframe, from the full window
  std::vector<double> inv_depth;      // every scene landmark, from the full window
  MarginalPrior prior;                // the leaving keyframe's, on scene keyframes 1..K-1
};

// Full window with the leaving keyframe free (held: scene keyframe 1 and
// the last), solved from the truth; then the leaving keyframe's terms
// marginalised at that optimum.
Windows solve_full_and_marginalise(const BundleScene& scene) {
  const int K = static_cast<int>(scene.T_cam_world.size());
  std::vector<int> order = {1, kLeaving};
  for (int k = 2; k < K; ++k) order.push_back(k);
  auto all = [](int) { return true; };
  auto full = std::make_unique<BundleProblem>();
  fill(scene, order, scene.T_cam_world, test::true_inv_depths(scene), all, full.get());
  full->keyframe(K - 1).pose_fixed = true;
  BundleAdjuster adjuster(tight_options());
  const BundleReport report = adjuster.solve(*full);
  EXPECT_TRUE(report.ok && report.converged) << report.reason;

  Windows w;
  w.optimum.resize(at(K));
  for (int i = 0; i < K; ++i) w.optimum[at(order[at(i)])] = full->keyframe(i).T_cam_world;
  w.inv_depth = inv_depths_of(scene, *full, all);

  std::vector<int> identity;
  for (int k = 0; k < K; ++k) identity.push_back(k);
  auto leaving = std::make_unique<BundleProblem>();
  fill(scene, identity, w.optimum, w.inv_depth, [](int host) { return host == kLeaving; }, leaving.get());
  EXPECT_TRUE(adjuster.marginalize_first_keyframe(*leaving, &w.prior));
  return w;
}

// The window without the leaving keyframe, started off the optimum.
std::unique_ptr<BundleProblem> remaining_window(const BundleScene& scene, const Windows& w, bool with_prior) {
  const int K = static_cast<int>(scene.T_cam_world.size());
  std::vector<int> order;
  for (int k = 1; k < K; ++k) order.push_back(k);
  std::vector<SE3> start = w.optimum;
  Prng prng(77);
  for (int k = 2; k + 1 < K; ++k) {  // scene keyframes 1 and K-1 are held, as in the full window
    Vec6 xi;
    xi.head<3>() = 0.003 * test::unit_vector(prng);
    xi.tail<3>() = 0.002 * test::unit_vector(prng);
    start[at(k)] = SE3::exp(xi) * start[at(k)];
  }
  std::vector<double> inv_depth = w.inv_depth;
  for (double& d : inv_depth) d *= prng.uniform_in(0.95, 1.05);
  auto problem = std::make_unique<BundleProblem>();
  fill(scene, order, start, inv_depth, [](int host) { return host != kLeaving; }, problem.get());
  problem->keyframe(K - 2).pose_fixed = true;
  if (with_prior) {
    problem->marginal_prior() = w.prior;
    for (int b = 0; b < w.prior.num_blocks; ++b) problem->marginal_prior().keyframe[at(b)] = b;  // scene b+1
  }
  return problem;
}

test::PoseError deviation_from_optimum(const BundleProblem& problem, const Windows& w) {
  std::vector<SE3> expected(w.optimum.begin() + 1, w.optimum.end());
  return test::max_pose_error_of(test::poses_of(problem), expected);
}

TEST(MarginalPrior, KeepsTheLeavingKeyframesInformation) {
  const BundleScene scene = test::make_bundle_scene(61);
  const Windows w = solve_full_and_marginalise(scene);
  ASSERT_EQ(w.prior.num_blocks, 6);
  EXPECT_TRUE(w.prior.H.isApprox(w.prior.H.transpose()));
  EXPECT_GE(Eigen::SelfAdjointEigenSolver<MarginalPrior::Matrix>(w.prior.H).eigenvalues().minCoeff(),
            -1e-9 * w.prior.H.norm());

  BundleAdjuster adjuster(tight_options());
  auto kept = remaining_window(scene, w, /*with_prior=*/true);
  auto dropped = remaining_window(scene, w, /*with_prior=*/false);
  ASSERT_TRUE(adjuster.solve(*kept).ok);
  ASSERT_TRUE(adjuster.solve(*dropped).ok);
  const test::PoseError e_kept = deviation_from_optimum(*kept, w);
  const test::PoseError e_dropped = deviation_from_optimum(*dropped, w);
  std::printf("remaining window vs the full window's optimum: marginalised %.2e m / %.2e rad, dropped %.2e m / %.2e rad\n",
              e_kept.translation_m, e_kept.rotation_rad, e_dropped.translation_m, e_dropped.rotation_rad);
  // The leaving keyframe's terms are quadratic in the prior, exact at the
  // optimum: the reduced window comes back to it from 3 mm / 0.1 deg away.
  EXPECT_LT(e_kept.translation_m, 1e-7);
  EXPECT_LT(e_kept.rotation_rad, 1e-7);
  EXPECT_GT(e_dropped.translation_m, 100.0 * e_kept.translation_m);
  EXPECT_GT(e_dropped.translation_m, 1e-5);
}

TEST(MarginalPrior, SolveAndMarginaliseDoNotAllocate) {
  const BundleScene scene = test::make_bundle_scene(63);
  const Windows w = solve_full_and_marginalise(scene);
  auto problem = remaining_window(scene, w, /*with_prior=*/true);
  auto adjuster = std::make_unique<BundleAdjuster>();
  auto next = std::make_unique<MarginalPrior>();
  const std::size_t before = test::allocation_count();
  const BundleReport report = adjuster->solve(*problem);
  problem->keyframe(problem->num_keyframes() - 1).pose_fixed = false;  // marginalisation frees every pose
  const bool marginalised = adjuster->marginalize_first_keyframe(*problem, next.get());
  const std::size_t after = test::allocation_count();
  ASSERT_TRUE(report.ok);
  EXPECT_TRUE(marginalised);
  EXPECT_GE(report.iterations, 2);
  EXPECT_EQ(after - before, 0u);
}

TEST(MarginalPrior, RefusesBadPriorsAndUnconstrainedKeyframes) {
  const BundleScene scene = test::make_bundle_scene(65);
  const Windows w = solve_full_and_marginalise(scene);
  auto problem = remaining_window(scene, w, /*with_prior=*/true);
  BundleAdjuster adjuster;
  problem->marginal_prior().keyframe[0] = problem->num_keyframes();
  const BundleReport report = adjuster.solve(*problem);
  EXPECT_FALSE(report.ok);
  EXPECT_NE(std::string(report.reason).find("marginal prior"), std::string::npos) << report.reason;

  // A keyframe 0 that nothing ties to the others leaves no prior.
  auto lonely = std::make_unique<BundleProblem>();
  ASSERT_TRUE(lonely->add_keyframe({}).ok());
  ASSERT_TRUE(lonely->add_keyframe({.T_cam_world = SE3(Mat3::Identity(), Vec3(0.1, 0.0, 0.0))}).ok());
  MarginalPrior out;
  out.num_blocks = 3;
  EXPECT_FALSE(adjuster.marginalize_first_keyframe(*lonely, &out));
  EXPECT_EQ(out.num_blocks, 0);
}

}  // namespace
}  // namespace uno
