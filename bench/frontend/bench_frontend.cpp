// Front-end timings: pyramid build, corner detection, KLT with the
// forward-backward check, the affine refinement of the KLT results, at VGA (640x480, EuRoC / TartanAir size) and
// KITTI (1241x376) resolution. Images are real frames when the shared data
// is present ($UNO_DATA_DIR or ../shared/data), else a synthetic texture.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench_data.hpp"
#include "core/prng.hpp"
#include "frontend/affine_patch_refiner.hpp"
#include "frontend/corner_detector.hpp"
#include "frontend/image_pyramid.hpp"
#include "frontend/klt_tracker.hpp"
#include "uno/image.hpp"
#include "uno/tools/image_io.hpp"

namespace uno {
namespace {

constexpr int kLevels = 4;
constexpr int kCellPx = 32;
constexpr int kBorderPx = 8;
constexpr int kKltPoints = 300;

// Sum of random sinusoids over several octaves, shifted by (dx, dy).
Image synthetic(int width, int height, double dx, double dy) {
  Prng prng(7);
  struct Wave { double kx, ky, phase; };
  std::vector<Wave> waves;
  for (int i = 0; i < 16; ++i) {
    const double k = 2.0 * M_PI / (6.0 * std::pow(160.0 / 6.0, prng.uniform01()));
    const double a = 2.0 * M_PI * prng.uniform01();
    waves.push_back({k * std::cos(a), k * std::sin(a), 2.0 * M_PI * prng.uniform01()});
  }
  Image image(width, height);
  for (int y = 0; y < height; ++y)
    for (int x = 0; x < width; ++x) {
      double v = 128.0;
      for (const Wave& w : waves) v += 7.0 * std::sin(w.kx * (x - dx) + w.ky * (y - dy) + w.phase);
      image.at(x, y) = static_cast<std::uint8_t>(std::lround(std::fmin(255.0, std::fmax(0.0, v))));
    }
  return image;
}

struct FramePair {
  Image a, b;
  std::string source;
};

// A pair of nearby frames of a shared sequence with the requested size, or
// a synthetic pair. 640x480: TartanAir 50 -> 51 (low-texture corridor);
// 1241x376: KITTI 01 0 -> 1 (real car on a highway ramp).
FramePair frames(int width, int height) {
  struct Source {
    const char* sequence;
    std::size_t first;
  };
  const Source source = width == 640 ? Source{"tartanair_P000_189", 50} : Source{"kitti01_0000_0050", 0};
  const auto dir = bench::data_dir() / source.sequence / "images";
  FramePair pair;
  if (std::filesystem::is_directory(dir)) {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir)) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.size() > source.first + 1 && read_gray_image(files[source.first].string(), &pair.a).ok() &&
        read_gray_image(files[source.first + 1].string(), &pair.b).ok() && pair.a.width() == width &&
        pair.a.height() == height) {
      pair.source = std::string(source.sequence) + " " + std::to_string(source.first) + "->" +
                    std::to_string(source.first + 1);
      return pair;
    }
  }
  pair.a = synthetic(width, height, 0.0, 0.0);
  pair.b = synthetic(width, height, 3.4, -1.3);
  pair.source = "synthetic";
  return pair;
}

void BM_PyramidBuild(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0));
  const int h = static_cast<int>(state.range(1));
  const FramePair f = frames(w, h);
  ImagePyramid pyramid;
  if (!pyramid.configure(w, h, kLevels).ok()) return state.SkipWithError("configure");
  for (auto _ : state) {
    pyramid.build(f.a.view());
    benchmark::DoNotOptimize(pyramid.level(kLevels - 1).data);
  }
  state.SetLabel(f.source);
}

void BM_CornerDetect(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0));
  const int h = static_cast<int>(state.range(1));
  const FramePair f = frames(w, h);
  CornerDetector detector;
  if (!detector.configure(w, h, kCellPx, kBorderPx).ok()) return state.SkipWithError("configure");
  std::vector<Corner> corners(2048);
  int n = 0;
  for (auto _ : state) {
    n = detector.detect(f.a.view(), {}, corners);
    benchmark::DoNotOptimize(corners.data());
  }
  state.counters["corners"] = n;
  state.SetLabel(f.source);
}

// A frame pair set up for KLT: both pyramids built, and the first frame's
// corners (at most kKltPoints) to track from it.
struct KltSetup {
  ImagePyramid prev, cur;
  KltTracker klt;
  std::vector<Vec2f> prev_uv;
};

bool set_up_klt(const FramePair& f, int w, int h, KltSetup* s) {
  CornerDetector detector;
  if (!s->prev.configure(w, h, kLevels).ok() || !s->cur.configure(w, h, kLevels).ok() ||
      !detector.configure(w, h, 16, kBorderPx).ok() || !s->klt.configure(kKltPoints, KltParams{}).ok()) {
    return false;
  }
  s->prev.build(f.a.view());
  s->cur.build(f.b.view());
  std::vector<Corner> corners(kKltPoints);
  const int n = detector.detect(f.a.view(), {}, corners);
  for (int i = 0; i < n; ++i) s->prev_uv.push_back(corners[static_cast<std::size_t>(i)].uv_px);
  return true;
}

void BM_KltTrack(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0));
  const int h = static_cast<int>(state.range(1));
  const FramePair f = frames(w, h);
  KltSetup s;
  if (!set_up_klt(f, w, h, &s)) return state.SkipWithError("configure");
  std::vector<Vec2f> cur_uv(s.prev_uv.size());
  std::vector<TrackStatus> status(s.prev_uv.size());
  for (auto _ : state) {
    cur_uv = s.prev_uv;
    s.klt.track(s.prev, s.cur, s.prev_uv, cur_uv, status);
    benchmark::DoNotOptimize(cur_uv.data());
  }
  int tracked = 0;
  for (TrackStatus st : status) tracked += st == TrackStatus::kTracked ? 1 : 0;
  state.counters["points"] = static_cast<double>(s.prev_uv.size());
  state.counters["tracked"] = tracked;
  state.SetLabel(f.source);
}

// The affine refinement of every KLT result against its first patch (the
// odometry's per-frame cost on top of KLT), templates made once outside
// the loop; each iteration refines from the KLT result with the warp the
// previous frame left (identity here).
void BM_AffineRefine(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0));
  const int h = static_cast<int>(state.range(1));
  const FramePair f = frames(w, h);
  KltSetup s;
  if (!set_up_klt(f, w, h, &s)) return state.SkipWithError("configure");
  std::vector<Vec2f> klt_uv = s.prev_uv;
  std::vector<TrackStatus> status(s.prev_uv.size());
  s.klt.track(s.prev, s.cur, s.prev_uv, klt_uv, status);
  const AffinePatchRefiner refiner;
  std::vector<PatchTemplate> templates(s.prev_uv.size());
  for (std::size_t i = 0; i < s.prev_uv.size(); ++i) refiner.make_template(f.a.view(), s.prev_uv[i], &templates[i]);
  std::vector<PatchTemplate> patches = templates;
  int refined = 0;
  for (auto _ : state) {
    refined = 0;
    for (std::size_t i = 0; i < klt_uv.size(); ++i) {
      if (status[i] != TrackStatus::kTracked) continue;
      patches[i] = templates[i];
      Vec2f uv = klt_uv[i];
      refined += refiner.refine(f.b.view(), &patches[i], &uv) ? 1 : 0;
      benchmark::DoNotOptimize(uv.data());
    }
  }
  state.counters["points"] = static_cast<double>(s.prev_uv.size());
  state.counters["refined"] = refined;
  state.SetLabel(f.source);
}

BENCHMARK(BM_PyramidBuild)->Args({640, 480})->Args({1241, 376})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CornerDetect)->Args({640, 480})->Args({1241, 376})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_KltTrack)->Args({640, 480})->Args({1241, 376})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_AffineRefine)->Args({640, 480})->Args({1241, 376})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace uno
