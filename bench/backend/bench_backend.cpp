// One sliding-window bundle adjustment: K = 7 keyframes, ~150 landmarks,
// 0.5 px noise at f = 500 px, started from poses perturbed by 5 cm / 2 deg
// and inverse depths by 20 % (the tests' case). Each iteration restores the
// perturbed start (a few hundred doubles) and solves. Also the
// marginalisation of the oldest keyframe when the window slides.
#include <memory>

#include <benchmark/benchmark.h>

#include "backend/bundle_adjuster.hpp"
#include "bundle_scene.hpp"
#include "photometric_scene.hpp"

namespace uno {
namespace {

// Times solves of *problem, its keyframes and landmarks restored from
// `start` before each; lm_iters: LM iterations per solve. A failed solve, or
// with require_converged an unconverged one, is the benchmark's error.
void time_solves(benchmark::State& state, const BundleProblem& start, BundleProblem* problem, bool require_converged) {
  BundleAdjuster adjuster;
  long iterations = 0;
  for (auto _ : state) {
    for (int k = 0; k < start.num_keyframes(); ++k) problem->keyframe(k) = start.keyframe(k);
    for (int l = 0; l < start.num_landmarks(); ++l) problem->landmark(l) = start.landmark(l);
    const BundleReport report = adjuster.solve(*problem);
    if (!report.ok || (require_converged && !report.converged)) state.SkipWithError("solve failed");
    iterations += report.iterations;
    benchmark::DoNotOptimize(report);
  }
  state.counters["lm_iters"] = benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
}

void BM_BundleAdjustK7(benchmark::State& state) {
  const test::BundleScene scene = test::make_bundle_scene(1, {.landmarks = static_cast<int>(state.range(0))});
  auto start = std::make_unique<BundleProblem>();
  test::fill_perturbed_problem(scene, 101, {}, start.get());
  auto problem = std::make_unique<BundleProblem>();
  *problem = *start;
  time_solves(state, *start, problem.get(), /*require_converged=*/true);
  state.counters["observations"] = static_cast<double>(problem->num_observations());
}
BENCHMARK(BM_BundleAdjustK7)->Arg(150)->Arg(300)->Unit(benchmark::kMicrosecond);

// The full reduced system: every keyframe with its affine depth map (A, B)
// as unknowns (6 * 6 + 7 * 2 = 50 unknowns), every landmark with a prior,
// and pose-graph edges between neighbours.
void BM_BundleAdjustK7AffineEdges(benchmark::State& state) {
  const test::BundleScene scene = test::make_bundle_scene(1, {.landmarks = 150});
  auto start = std::make_unique<BundleProblem>();
  test::fill_perturbed_problem(scene, 101, {}, start.get());
  for (int k = 0; k < start->num_keyframes(); ++k) {
    start->keyframe(k).has_affine = true;
    start->keyframe(k).affine_scale = 0.8;
    start->keyframe(k).affine_shift_m = 0.1;
  }
  for (int l = 0; l < start->num_landmarks(); ++l) {
    start->landmark(l).prior_depth = (scene.landmarks[static_cast<std::size_t>(l)].depth_m - 0.2) / 0.9;
    start->landmark(l).prior_weight = 0.05;
  }
  for (int i = 0; i + 1 < start->num_keyframes(); ++i) {
    RelativePoseEdge edge{.keyframe_i = i, .keyframe_j = i + 1,
                          .T_j_i = scene.T_cam_world[static_cast<std::size_t>(i + 1)] *
                                   scene.T_cam_world[static_cast<std::size_t>(i)].inverse()};
    edge.information *= 1e2;
    if (!start->add_relative_pose_edge(edge).ok()) std::abort();
  }
  auto problem = std::make_unique<BundleProblem>();
  *problem = *start;
  time_solves(state, *start, problem.get(), /*require_converged=*/false);
}
BENCHMARK(BM_BundleAdjustK7AffineEdges)->Unit(benchmark::kMicrosecond);

// Marginalising the oldest keyframe when the window slides: the system of
// the terms that leave with it (all ~150 landmarks here, an upper bound:
// in the pipeline only those keyframe 0 hosts) and the Schur complement of
// its pose, at the solved window.
void BM_MarginaliseOldestK7(benchmark::State& state) {
  const test::BundleScene scene = test::make_bundle_scene(1, {.landmarks = 150});
  auto problem = std::make_unique<BundleProblem>();
  test::fill_true_problem(scene, problem.get());
  problem->set_scale_gauge({.keyframe_a = -1});
  auto prior = std::make_unique<MarginalPrior>();
  BundleAdjuster adjuster;
  for (auto _ : state) {
    if (!adjuster.marginalize_first_keyframe(*problem, prior.get())) state.SkipWithError("marginalisation failed");
    benchmark::DoNotOptimize(prior->H.data());
  }
}
BENCHMARK(BM_MarginaliseOldestK7)->Unit(benchmark::kMicrosecond);

// The photometric term alone, K = 7 keyframes of 640 x 480 at f = 500 px
// looking at a textured plane, the window's budget of points (36 per
// keyframe), 3 levels; keyframes 2.. start 2-3 cm and ~0.6 deg off, the
// depths 5 % off. Each iteration restores the start and solves.
// range(0): photometric_max_keyframe_gap; range(1): depth search steps.
void BM_PhotometricK7(benchmark::State& state) {
  const test::PhotometricScene scene = test::make_photometric_scene({.keyframes = 7,
                                                                     .width = 640,
                                                                     .height = 480,
                                                                     .focal_px = 500.0,
                                                                     .step_m = 0.05,
                                                                     .points_per_keyframe = kMaxPhotometricPoints / 7});
  auto start = std::make_unique<BundleProblem>();
  test::fill_photometric_problem(scene, 3, start.get());
  for (int k = 2; k < 7; ++k) {
    start->keyframe(k).T_cam_world = SE3::exp((Vec6() << 0.02, -0.01, 0.015, 0.006, -0.004, 0.005).finished() *
                                              (k % 2 ? 1.0 : -1.0)) *
                                     start->keyframe(k).T_cam_world;
  }
  for (int p = 0; p < start->num_photometric_points(); ++p) start->photometric_point(p).inv_depth_per_m *= 1.05;
  auto problem = std::make_unique<BundleProblem>(*start);
  BundleAdjusterOptions options;
  options.photometric_weight = 4e-3;
  options.brightness_prior_weight = 4e-3;
  options.photometric_max_keyframe_gap = static_cast<int>(state.range(0));
  options.photometric_depth_search_steps = static_cast<int>(state.range(1));
  auto adjuster = std::make_unique<BundleAdjuster>(options);
  long iterations = 0;
  for (auto _ : state) {
    *problem = *start;
    const BundleReport report = adjuster->solve(*problem);
    if (!report.ok) state.SkipWithError("solve failed");
    iterations += report.iterations;
    state.counters["pairs"] = report.photometric_residuals;
    benchmark::DoNotOptimize(report);
  }
  state.counters["lm_iters"] = benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
  state.counters["points"] = static_cast<double>(start->num_photometric_points());
}
// The defaults (gap 3, 4 steps), then the cheaper settings the record weighs.
BENCHMARK(BM_PhotometricK7)->Args({3, 4})->Args({1, 4})->Args({3, 1})->Args({1, 1})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace uno
