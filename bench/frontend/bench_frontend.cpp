// Front-end timings: pyramid build, corner detection, KLT with the
// forward-backward check, at VGA (640x480, EuRoC / TartanAir size) and
// KITTI (1241x376) resolution. Images are real frames when the shared data
// is present ($UNO_DATA_DIR or ../shared/data), else a synthetic texture.
#include <benchmark/benchmark.h>

#include <png.h>

#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <string>
#include <vector>

#include "core/prng.hpp"
#include "frontend/corner_detector.hpp"
#include "frontend/image_pyramid.hpp"
#include "frontend/klt_tracker.hpp"
#include "uno/image.hpp"

namespace uno {
namespace {

constexpr int kLevels = 4;
constexpr int kCellPx = 32;
constexpr int kBorderPx = 8;
constexpr int kKltPoints = 300;

std::filesystem::path data_dir() {
  if (const char* env = std::getenv("UNO_DATA_DIR"); env != nullptr && *env != '\0') return env;
  return UNO_BENCH_DEFAULT_DATA_DIR;
}

bool read_png_gray(const std::filesystem::path& path, Image* out) {
  png_image png;
  std::memset(&png, 0, sizeof(png));
  png.version = PNG_IMAGE_VERSION;
  if (png_image_begin_read_from_file(&png, path.c_str()) == 0) return false;
  png.format = PNG_FORMAT_GRAY;
  out->resize(static_cast<int>(png.width), static_cast<int>(png.height));
  const bool ok = png_image_finish_read(&png, nullptr, out->data(), static_cast<png_int_32>(png.width), nullptr) != 0;
  png_image_free(&png);
  return ok;
}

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

// Two consecutive frames of a shared sequence with the requested size, or
// a synthetic pair.
FramePair frames(int width, int height) {
  const char* sequence = width == 640 ? "tartanair_P000_189" : "dev_car";
  const auto dir = data_dir() / sequence / "images";
  FramePair pair;
  if (std::filesystem::is_directory(dir)) {
    std::vector<std::filesystem::path> files;
    for (const auto& e : std::filesystem::directory_iterator(dir)) files.push_back(e.path());
    std::sort(files.begin(), files.end());
    if (files.size() >= 2 && read_png_gray(files[0], &pair.a) && read_png_gray(files[1], &pair.b) &&
        pair.a.width() == width && pair.a.height() == height) {
      pair.source = sequence;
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

void BM_KltTrack(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0));
  const int h = static_cast<int>(state.range(1));
  const FramePair f = frames(w, h);
  ImagePyramid prev, cur;
  CornerDetector detector;
  KltTracker klt;
  if (!prev.configure(w, h, kLevels).ok() || !cur.configure(w, h, kLevels).ok() ||
      !detector.configure(w, h, 16, kBorderPx).ok() || !klt.configure(kKltPoints, KltParams{}).ok()) {
    return state.SkipWithError("configure");
  }
  prev.build(f.a.view());
  cur.build(f.b.view());
  std::vector<Corner> corners(kKltPoints);
  const int n = detector.detect(f.a.view(), {}, corners);
  std::vector<Vec2f> prev_uv;
  for (int i = 0; i < n; ++i) prev_uv.push_back(corners[static_cast<std::size_t>(i)].uv_px);
  std::vector<Vec2f> cur_uv(prev_uv.size());
  std::vector<TrackStatus> status(prev_uv.size());
  for (auto _ : state) {
    cur_uv = prev_uv;
    klt.track(prev, cur, prev_uv, cur_uv, status);
    benchmark::DoNotOptimize(cur_uv.data());
  }
  int tracked = 0;
  for (TrackStatus s : status) tracked += s == TrackStatus::kTracked ? 1 : 0;
  state.counters["points"] = n;
  state.counters["tracked"] = tracked;
  state.SetLabel(f.source);
}

BENCHMARK(BM_PyramidBuild)->Args({640, 480})->Args({1241, 376})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_CornerDetect)->Args({640, 480})->Args({1241, 376})->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_KltTrack)->Args({640, 480})->Args({1241, 376})->Unit(benchmark::kMicrosecond);

}  // namespace
}  // namespace uno
