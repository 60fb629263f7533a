// One sliding-window bundle adjustment: K = 7 keyframes, ~150 landmarks,
// 0.5 px noise at f = 500 px, started from poses perturbed by 5 cm / 2 deg
// and inverse depths by 20 % (the tests' case). Each iteration restores the
// perturbed start (a few hundred doubles) and solves.
#include <memory>

#include <benchmark/benchmark.h>

#include "backend/bundle_adjuster.hpp"
#include "bundle_scene.hpp"

namespace uno {
namespace {

void BM_BundleAdjustK7(benchmark::State& state) {
  const test::BundleScene scene = test::make_bundle_scene(1, {.landmarks = static_cast<int>(state.range(0))});
  auto start = std::make_unique<BundleProblem>();
  test::fill_perturbed_problem(scene, 101, {}, start.get());
  auto problem = std::make_unique<BundleProblem>();
  *problem = *start;
  BundleAdjuster adjuster;
  long iterations = 0;
  for (auto _ : state) {
    for (int k = 0; k < start->num_keyframes(); ++k) problem->keyframe(k) = start->keyframe(k);
    for (int l = 0; l < start->num_landmarks(); ++l) problem->landmark(l) = start->landmark(l);
    const BundleReport report = adjuster.solve(*problem);
    if (!report.ok || !report.converged) state.SkipWithError("solve failed");
    iterations += report.iterations;
    benchmark::DoNotOptimize(report);
  }
  state.counters["lm_iters"] = benchmark::Counter(static_cast<double>(iterations), benchmark::Counter::kAvgIterations);
  state.counters["observations"] = static_cast<double>(problem->num_observations());
}
BENCHMARK(BM_BundleAdjustK7)->Arg(150)->Arg(300)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace uno
