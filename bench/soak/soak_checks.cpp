#include "soak_checks.hpp"

#include <algorithm>
#include <cstdio>
#include <functional>

namespace uno::soak {
namespace {

// The first window holds the start-up (configure, initialisation, the
// first keyframes filling the window): flatness is judged from the second.
constexpr std::size_t kWarmupSamples = 1;
// Resident memory may move by page-cache noise and the allocator's
// trimming, not by a leak: a leak of even 100 bytes a frame passes 2 MiB
// within 20,000 frames.
constexpr double kRssSlackKib = 2048;
// Per-frame CPU time: the median of the last windows against the median of
// the first (after warm-up); the scene differs from window to window, so
// some spread is the scene's, not a creep.
constexpr double kFrameTimeCreepRatio = 1.5;
constexpr std::size_t kTimeWindows = 3;
// A step between consecutive poses this many times the median is a jump
// (a ping-pong turn is a stop, never a jump).
constexpr double kMaxStepOverMedian = 25;

double median_of(std::vector<double> v) {
  if (v.empty()) return 0;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(v.size() / 2), v.end());
  return v[v.size() / 2];
}

struct Curve {
  double first = 0, last = 0, max = 0;
};

Curve curve_of(const std::vector<Sample>& samples, const std::function<double(const Sample&)>& value) {
  Curve c{value(samples[kWarmupSamples]), value(samples.back()), 0};
  for (const Sample& s : samples) c.max = std::max(c.max, value(s));
  return c;
}

double window_median(const std::vector<Sample>& samples, std::size_t from) {
  std::vector<double> v;
  for (std::size_t i = from; i < std::min(samples.size(), from + kTimeWindows); ++i)
    v.push_back(samples[i].frame_cpu_ms);
  return median_of(v);
}

bool check(bool ok, const char* what) {
  if (!ok) std::printf("FAIL: %s\n", what);
  return ok;
}

}  // namespace

TrajectorySummary summarise_steps(std::vector<double> steps, int poses, int non_finite, int recovered) {
  TrajectorySummary t;
  t.poses = poses;
  t.non_finite = non_finite;
  t.recovered = recovered;
  for (double s : steps) t.max_step = std::max(t.max_step, s);
  t.median_step = median_of(std::move(steps));
  return t;
}

bool report(const std::vector<Sample>& curve, const TrajectorySummary& trajectory, const OdometryStats& stats) {
  const Curve rss = curve_of(curve, [](const Sample& s) { return static_cast<double>(s.process.rss_kib); });
  const Curve fds = curve_of(curve, [](const Sample& s) { return static_cast<double>(s.process.open_fds); });
  const Curve threads = curve_of(curve, [](const Sample& s) { return static_cast<double>(s.process.threads); });
  const Curve ms = curve_of(curve, [](const Sample& s) { return s.frame_cpu_ms; });
  std::printf("%-20s %12s %12s %12s   (first: after the first window of %d frames)\n", "curve", "first", "last", "max",
              curve.front().frames);
  std::printf("%-20s %12.0f %12.0f %12.0f\n", "RSS KiB", rss.first, rss.last, rss.max);
  std::printf("%-20s %12.0f %12.0f %12.0f\n", "open fds", fds.first, fds.last, fds.max);
  std::printf("%-20s %12.0f %12.0f %12.0f\n", "threads", threads.first, threads.last, threads.max);
  std::printf("%-20s %12.3f %12.3f %12.3f\n", "CPU ms / frame", ms.first, ms.last, ms.max);
  const double early_ms = window_median(curve, kWarmupSamples);
  const double late_ms = window_median(curve, curve.size() - kTimeWindows);
  std::printf("CPU ms / frame, median of %zu windows: early %.3f, late %.3f\n", kTimeWindows, early_ms, late_ms);
  std::printf(
      "poses %d of %llu frames (estimated %llu, without %llu), recovered %d, re-initialisations %llu, keyframes %llu, "
      "non-finite %d\n",
      trajectory.poses, static_cast<unsigned long long>(stats.frames), static_cast<unsigned long long>(stats.estimated),
      static_cast<unsigned long long>(stats.without_pose), trajectory.recovered,
      static_cast<unsigned long long>(stats.reinitialisations), static_cast<unsigned long long>(stats.keyframes),
      trajectory.non_finite);
  std::printf("step between poses: median %.6f, max %.6f (x%.1f)\n", trajectory.median_step, trajectory.max_step,
              trajectory.median_step > 0 ? trajectory.max_step / trajectory.median_step : 0.0);
  std::printf("re-localisations %llu, predicted only %llu\n", static_cast<unsigned long long>(stats.relocalisations),
              static_cast<unsigned long long>(stats.predicted));
  if (trajectory.black_frames > 0) {
    std::printf("blackouts: %d black frames (%d given an estimate), %d of %d recovered, at most %d frames to track\n",
                trajectory.black_frames, trajectory.estimated_in_blackouts, trajectory.blackouts_recovered,
                trajectory.blackouts, trajectory.max_frames_to_track);
  }
  bool ok = true;
  ok &= check(rss.last <= rss.first + kRssSlackKib, "resident memory grew");
  ok &= check(fds.max == fds.first && fds.last == fds.first, "open file descriptors changed");
  ok &= check(threads.max == threads.first && threads.last == threads.first, "thread count changed");
  ok &= check(late_ms <= kFrameTimeCreepRatio * early_ms, "per-frame time crept");
  ok &= check(trajectory.non_finite == 0, "non-finite poses");
  ok &= check(trajectory.poses > 0 && trajectory.max_step <= kMaxStepOverMedian * trajectory.median_step,
              "the trajectory jumped");
  ok &= check(trajectory.blackouts_recovered == trajectory.blackouts, "tracking did not recover after a blackout");
  // Placeholders (before an initialisation, predicted only) do not count.
  // Black frames show nothing to estimate from: they leave the count on
  // both sides (an estimate bridged over them is not one of the frames
  // that could be seen), while the frames after a blackout, until tracking
  // is back, stay in it as misses.
  const auto seen = stats.frames - static_cast<std::uint64_t>(trajectory.black_frames);
  const auto estimated_seen = stats.estimated - static_cast<std::uint64_t>(trajectory.estimated_in_blackouts);
  ok &= check(estimated_seen >= seen * 9 / 10, "fewer than 90 % of the frames seen have an estimated pose");
  std::printf("uno_soak: %s\n", ok ? "PASS" : "FAIL");
  return ok;
}

}  // namespace uno::soak
