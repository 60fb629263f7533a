// Cost of the geometric expert's pieces: the minimal solver, one RANSAC
// hypothesise-and-verify step, and a whole estimate() on a typical frame
// pair (300 tracks, 30 % outliers, 0.5 px noise).
#include <benchmark/benchmark.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "core/prng.hpp"
#include "geometry/essential_ransac.hpp"
#include "geometry/five_point.hpp"
#include "geometry/geometric_expert.hpp"
#include "geometry/homography_ransac.hpp"
#include "support/random_draws.hpp"

namespace uno {
namespace {

constexpr double kFocalPx = 500.0;
constexpr int kPoints = 300;
constexpr double kOutlierFraction = 0.3;
constexpr double kNoisePx = 0.5;

struct Pair {
  std::vector<Vec2> ref, cur;
  std::vector<Vec3> ref_h, cur_h;
};

// Points 4-12 m ahead, a sideways-and-forward step with a few degrees of turn.
Pair make_pair(std::uint64_t seed) {
  Prng prng(seed);
  auto uniform = [&](double lo, double hi) { return lo + (hi - lo) * prng.uniform01(); };
  const Mat3 R = so3_exp(Vec3(0.02, -0.06, 0.01));
  const Vec3 t(0.6, 0.05, 0.3);
  const double sigma = kNoisePx / kFocalPx;
  Pair p;
  while (static_cast<int>(p.ref.size()) < kPoints) {
    const double depth_m = uniform(4, 12);
    const Vec3 X = depth_m * test::uniform_vec2(prng, -0.6, 0.6).homogeneous();
    const Vec3 Xc = R * X + t;
    if (Xc.z() < 0.1) continue;
    p.ref.push_back(X.hnormalized() + sigma * test::gaussian_vec2(prng));
    p.cur.push_back(Xc.hnormalized() + sigma * test::gaussian_vec2(prng));
  }
  for (int i = 0; i < kPoints; ++i) {
    if (uniform(0, 1) < kOutlierFraction) p.cur[i] = test::uniform_vec2(prng, -0.6, 0.6);
    p.ref_h.emplace_back(p.ref[i].x(), p.ref[i].y(), 1.0);
    p.cur_h.emplace_back(p.cur[i].x(), p.cur[i].y(), 1.0);
  }
  return p;
}

void BM_FivePointSolve(benchmark::State& state) {
  const Pair p = make_pair(1);
  Vec3 r[kFivePointSampleSize], c[kFivePointSampleSize];
  for (int k = 0; k < kFivePointSampleSize; ++k) {
    r[k] = p.ref_h[k * 7];
    c[k] = p.cur_h[k * 7];
  }
  Mat3 E[kFivePointMaxSolutions];
  for (auto _ : state) {
    benchmark::DoNotOptimize(solve_five_point(r, c, E));
    benchmark::ClobberMemory();
  }
}
BENCHMARK(BM_FivePointSolve);

// One hypothesise-and-verify step of kStep on the pair, the threshold one
// pixel: the bound on the best hypothesis starts infinite each time, the
// worst case of one iteration.
template <typename Hypothesis, auto kStep>
void time_ransac_step(benchmark::State& state) {
  const Pair p = make_pair(2);
  Prng prng(3);
  const double thr2 = (1.0 / kFocalPx) * (1.0 / kFocalPx);
  for (auto _ : state) {
    Hypothesis best;
    benchmark::DoNotOptimize(kStep(p.ref_h, p.cur_h, thr2, prng, best));
  }
}

// Draw 5, solve, score every solution on all 300 points (no early exit).
void BM_EssentialRansacIteration(benchmark::State& state) {
  time_ransac_step<EssentialHypothesis, essential_ransac_step>(state);
}
BENCHMARK(BM_EssentialRansacIteration);

void BM_HomographyRansacIteration(benchmark::State& state) {
  time_ransac_step<HomographyHypothesis, homography_ransac_step>(state);
}
BENCHMARK(BM_HomographyRansacIteration);

// Both RANSACs, refinements, GRIC, cheirality: what the tracker pays per frame pair.
void BM_EstimateThreeHundredPoints(benchmark::State& state) {
  const Pair p = make_pair(4);
  GeometricExpert expert;
  RelativePoseParams params;
  params.inlier_threshold_norm = 1.0 / kFocalPx;
  if (!expert.configure(kMaxGeometryPoints, params).ok()) {
    state.SkipWithError("configure failed");
    return;
  }
  std::vector<std::uint8_t> mask(kPoints);
  std::uint64_t seed = 0;
  int essential = 0;
  for (auto _ : state) {
    const RelativePose pose = expert.estimate(p.ref, p.cur, seed++, mask);
    essential += pose.model == RelativePoseModel::kEssential ? 1 : 0;
    benchmark::DoNotOptimize(pose);
  }
  state.counters["essential_share"] = benchmark::Counter(essential, benchmark::Counter::kAvgIterations);
}
BENCHMARK(BM_EstimateThreeHundredPoints)->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace uno
