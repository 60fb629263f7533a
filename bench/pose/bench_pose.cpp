// Timing of the absolute-pose kernels on synthetic scenes (f = 500 px,
// 0.5 px noise, points at 4-6 m).
#include <vector>

#include <benchmark/benchmark.h>

#include "pose/p3p.hpp"
#include "pose/pnp.hpp"
#include "pose/reprojection_jacobian.hpp"
#include "pose/triangulation.hpp"
#include "pose_scene.hpp"

namespace uno {
namespace {

constexpr int kP3pCases = 1024;
constexpr int kScenePoints = 200;
constexpr double kNoise_px = 0.5;
constexpr double kThreshold_norm = 3.0 * kNoise_px / test::kSceneFocal_px;

struct P3pCase {
  Vec3 p_world[3];
  Vec3 bearing[3];
};

std::vector<P3pCase> p3p_cases() {
  Prng prng(1);
  std::vector<P3pCase> cases(kP3pCases);
  for (P3pCase& c : cases) {
    const SE3 T_cam_world = test::random_pose(prng);
    for (int i = 0; i < 3; ++i) {
      c.p_world[i] = test::random_point_in_view(prng, T_cam_world.inverse(), 4.0, 6.0);
      c.bearing[i] = (T_cam_world * c.p_world[i]).normalized();
    }
  }
  return cases;
}

void BM_P3p(benchmark::State& state) {
  const std::vector<P3pCase> cases = p3p_cases();
  std::size_t k = 0;
  int solutions = 0;
  for (auto _ : state) {
    SE3 out[kMaxP3pSolutions];
    solutions += solve_p3p(cases[k].p_world, cases[k].bearing, out);
    benchmark::DoNotOptimize(out);
    k = (k + 1) % cases.size();
  }
  state.counters["solutions"] = benchmark::Counter(solutions, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_P3p);

PnpSolver configured_solver() {
  PnpSolver solver;
  if (!solver.configure(kMaxPnpPoints, {.inlier_threshold_norm = kThreshold_norm}).ok()) std::abort();
  return solver;
}

// Arg: outlier percentage.
void BM_PnpRansacRefine(benchmark::State& state) {
  const test::PnpScene scene = test::make_scene(
      7, {.n_points = kScenePoints, .noise_px = kNoise_px, .outlier_ratio = static_cast<double>(state.range(0)) / 100.0});
  PnpSolver solver = configured_solver();
  std::vector<std::uint8_t> mask(scene.p_world.size());
  std::uint64_t seed = 0;
  long hypotheses = 0, lm_iterations = 0;
  for (auto _ : state) {
    const PnpResult r = solver.solve(scene.p_world, scene.xy, seed++, mask);
    if (!r.ok) state.SkipWithError(r.reason);
    hypotheses += r.ransac_iterations;
    lm_iterations += r.refine_iterations;
    benchmark::DoNotOptimize(r);
  }
  state.counters["ransac_iters"] = benchmark::Counter(static_cast<double>(hypotheses), benchmark::Counter::kAvgIterations);
  state.counters["lm_iters"] = benchmark::Counter(static_cast<double>(lm_iterations), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_PnpRansacRefine)->Arg(20)->Arg(30)->Unit(benchmark::kMicrosecond);

// Args: outlier percentage, prior error of the camera centre in mm; the
// rotation error scales with it (100 mm <-> 3 degrees, the test's case).
void BM_PnpRefine(benchmark::State& state) {
  const test::PnpScene scene = test::make_scene(
      8, {.n_points = kScenePoints, .noise_px = kNoise_px, .outlier_ratio = static_cast<double>(state.range(0)) / 100.0});
  const double prior_m = static_cast<double>(state.range(1)) * 1e-3;
  constexpr double kPriorDegPerMetre = 30.0;
  const double prior_rad = kPriorDegPerMetre * prior_m * std::numbers::pi / 180.0;
  Vec6 xi;
  xi << prior_m * 0.6, -prior_m * 0.8, 0.0, prior_rad * 0.8, 0.0, prior_rad * 0.6;
  const SE3 T_init = SE3::exp(xi) * scene.T_cam_world;
  PnpSolver solver = configured_solver();
  std::vector<std::uint8_t> mask(scene.p_world.size());
  long lm_iterations = 0;
  for (auto _ : state) {
    const PnpResult r = solver.refine(scene.p_world, scene.xy, T_init, mask);
    if (!r.ok) state.SkipWithError(r.reason);
    lm_iterations += r.refine_iterations;
    benchmark::DoNotOptimize(r);
  }
  state.counters["lm_iters"] = benchmark::Counter(static_cast<double>(lm_iterations), benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_PnpRefine)->Args({0, 20})->Args({20, 20})->Args({20, 100})->Unit(benchmark::kMicrosecond);

void BM_TriangulateTwoView(benchmark::State& state) {
  const test::PnpScene scene = test::make_scene(9, {.n_points = kScenePoints, .noise_px = kNoise_px});
  const SE3 T_cur_world = SE3(so3_exp(Vec3(0.0, 0.02, 0.0)), Vec3(-0.3, 0.0, 0.0)) * scene.T_cam_world;
  const SE3 T_cur_ref = T_cur_world * scene.T_cam_world.inverse();
  std::vector<Vec2> xy_cur;
  for (const Vec3& p : scene.p_world) xy_cur.push_back(project_normalized(T_cur_world * p));
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(triangulate_two_view(T_cur_ref, scene.xy[k], xy_cur[k]));
    k = (k + 1) % xy_cur.size();
  }
}
BENCHMARK(BM_TriangulateTwoView);

void BM_TriangulateMultiView(benchmark::State& state) {
  const int n_views = static_cast<int>(state.range(0));
  Prng prng(10);
  const Vec3 p_world(0.3, -0.2, 5.0);
  std::vector<SE3> T_cam_world;
  std::vector<Vec2> xy;
  for (int v = 0; v < n_views; ++v) {
    T_cam_world.push_back(SE3(Mat3::Identity(), Vec3(-0.2 * v, 0.05 * v, 0.0)));
    xy.push_back(project_normalized(T_cam_world.back() * p_world) +
                 (kNoise_px / test::kSceneFocal_px) * test::gaussian_vec2(prng));
  }
  for (auto _ : state) {
    Vec3 p;
    benchmark::DoNotOptimize(triangulate_multi_view(T_cam_world, xy, &p));
    benchmark::DoNotOptimize(p);
  }
}
BENCHMARK(BM_TriangulateMultiView)->Arg(2)->Arg(8);

}  // namespace
}  // namespace uno
