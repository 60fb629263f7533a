// uno_soak: a long replay of a synthetic sequence looped back and forth
// (forward, then backward, so that the motion stays continuous at the
// turns) through one Odometry, watching what a days-long run on a board
// would show first: resident memory, open file descriptors and threads
// growing, the per-frame time creeping, the trajectory turning non-finite
// or jumping. Prints each curve's first, last and maximum, and exits 1 when
// a curve is not flat or the trajectory breaks (the checks below), so the
// same program is the CI's bounded soak and bench/'s 20,000-frame one:
//   build/bin/uno_soak --frames 20000            (bench/soak/README.md)
#include <time.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "blackout.hpp"
#include "process_sampler.hpp"
#include "soak_checks.hpp"
#include "uno/image.hpp"
#include "uno/odometry.hpp"
#include "uno/tools/synthetic.hpp"

namespace uno::soak {
namespace {

struct Options {
  int frames = 20000;
  std::string profile = "drone";
  int width = 320;
  int height = 240;
  int threads = 1;
  int sample_every = 250;
  BlackoutSchedule blackout;
};

bool parse_options(int argc, char** argv, Options& o) {
  for (int i = 1; i + 1 < argc; i += 2) {
    const std::string key = argv[i];
    const std::string value = argv[i + 1];
    if (key == "--frames")
      o.frames = std::atoi(value.c_str());
    else if (key == "--profile")
      o.profile = value;
    else if (key == "--width")
      o.width = std::atoi(value.c_str());
    else if (key == "--height")
      o.height = std::atoi(value.c_str());
    else if (key == "--threads")
      o.threads = std::atoi(value.c_str());
    else if (key == "--sample-every")
      o.sample_every = std::atoi(value.c_str());
    else if (key == "--blackout-every")
      o.blackout.every = std::atoi(value.c_str());
    else if (key == "--blackout-frames")
      o.blackout.frames = std::atoi(value.c_str());
    else
      return false;
  }
  return argc % 2 == 1 && o.frames > 0 && o.sample_every > 0 && o.frames >= 4 * o.sample_every &&
         o.blackout.every >= 0 && o.blackout.frames >= 0 && o.blackout.valid();
}

// Every frame's estimate: finite or not, the step from the previous pose,
// and after each blackout the first frame tracked against a map again.
class TrajectoryWatch final : public PoseSink {
 public:
  TrajectoryWatch(int frames, const BlackoutSchedule& blackout) : frames_(frames), blackout_(blackout) {
    steps_m_.reserve(static_cast<std::size_t>(frames));
    if (blackout.enabled()) first_tracked_.assign(static_cast<std::size_t>(frames / blackout.every + 1), -1);
  }
  Status write(const PoseEstimate& e) override {
    if (!e.has_pose()) return ok_status();
    ++poses_;
    if (e.state == TrackingState::kRecovered) ++recovered_;
    if (blackout_.covers(e.index) && e.state == TrackingState::kTracking) ++estimated_in_blackouts_;
    if (e.state == TrackingState::kTracking) note_tracked(e.index);
    const Vec3& t = e.T_world_cam.translation();
    if (!t.allFinite() || !e.T_world_cam.rotation().allFinite()) {
      ++non_finite_;
      return ok_status();
    }
    if (has_previous_) steps_m_.push_back((t - previous_).norm());
    previous_ = t;
    has_previous_ = true;
    return ok_status();
  }
  Status flush() override { return ok_status(); }
  TrajectorySummary summary() const {
    TrajectorySummary t = summarise_steps(steps_m_, poses_, non_finite_, recovered_);
    t.estimated_in_blackouts = estimated_in_blackouts_;
    t.black_frames = static_cast<int>(blackout_.black_frames(static_cast<std::uint64_t>(frames_)));
    // A blackout is judged when the whole stretch up to the next one was run.
    for (std::size_t q = 1; q < first_tracked_.size(); ++q) {
      if (static_cast<int>(q) * blackout_.every + blackout_.every - blackout_.frames > frames_) break;
      ++t.blackouts;
      if (first_tracked_[q] < 0) continue;
      ++t.blackouts_recovered;
      t.max_frames_to_track = std::max(t.max_frames_to_track, first_tracked_[q]);
    }
    return t;
  }

 private:
  // Frames from the end of the last blackout to `index`, kept per blackout.
  void note_tracked(std::uint64_t index) {
    if (!blackout_.enabled() || blackout_.covers(index)) return;
    const auto period = static_cast<std::uint64_t>(blackout_.every);
    const std::size_t q = static_cast<std::size_t>(index / period);
    if (q == 0 || q >= first_tracked_.size()) return;
    const int since_end = static_cast<int>(index % period);
    if (first_tracked_[q] < 0 || since_end < first_tracked_[q]) first_tracked_[q] = since_end;
  }

  int frames_;
  BlackoutSchedule blackout_;
  std::vector<double> steps_m_;
  std::vector<int> first_tracked_;  // per period: frames after its start (a blackout's end) to tracked; -1: never
  Vec3 previous_ = Vec3::Zero();
  bool has_previous_ = false;
  int poses_ = 0;
  int non_finite_ = 0;
  int recovered_ = 0;
  int estimated_in_blackouts_ = 0;
};

double cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

// The sequence's frames rendered once: the soak measures the odometry, not the renderer.
Result<std::vector<Image>> render_all(SyntheticSequence& sequence) {
  std::vector<Image> images;
  const auto n = *sequence.frame_count();
  for (std::uint64_t i = 0; i < n; ++i) {
    auto frame = sequence.render_frame(i);
    if (!frame) return frame.error();
    Image copy(frame->image.width, frame->image.height);
    for (int y = 0; y < copy.height(); ++y)
      for (int x = 0; x < copy.width(); ++x) copy.at(x, y) = frame->image.at(x, y);
    images.push_back(std::move(copy));
  }
  return images;
}

// Back and forth: 0 .. n-1, n-2 .. 1, 0 .. : the camera never teleports.
std::size_t ping_pong(std::uint64_t k, std::size_t n) {
  const std::uint64_t period = 2 * (n - 1);
  const std::uint64_t p = k % period;
  return static_cast<std::size_t>(p < n ? p : period - p);
}

int run(const Options& o) {
  auto profile = parse_motion_profile(o.profile);
  if (!profile) return std::fprintf(stderr, "uno_soak: %s\n", profile.error().message.c_str()), 2;
  auto sequence = SyntheticSequence::create({.profile = *profile, .width = o.width, .height = o.height});
  if (!sequence) return std::fprintf(stderr, "uno_soak: %s\n", sequence.error().message.c_str()), 2;
  auto images = render_all(**sequence);
  if (!images) return std::fprintf(stderr, "uno_soak: %s\n", images.error().message.c_str()), 2;
  OdometryConfig config;
  config.threads = o.threads;
  auto odometry = Odometry::create((*sequence)->camera(), config);
  if (!odometry) return std::fprintf(stderr, "uno_soak: %s\n", odometry.error().message.c_str()), 2;

  const TimeNs period_ns = 1'000'000'000 / frame_rate_hz(*profile);
  TrajectoryWatch watch(o.frames, o.blackout);
  const Image black(images->front().width(), images->front().height());  // all zero
  std::vector<Sample> curve;
  curve.reserve(static_cast<std::size_t>(o.frames / o.sample_every + 1));
  double window_cpu_s = 0;
  for (int k = 0; k < o.frames; ++k) {
    const Image& scene = (*images)[ping_pong(static_cast<std::uint64_t>(k), images->size())];
    const Image& image = o.blackout.covers(static_cast<std::uint64_t>(k)) ? black : scene;
    const Frame frame{static_cast<std::uint64_t>(k), k * period_ns, image.view()};
    const double start = cpu_seconds();
    if (Status s = (*odometry)->process(frame, watch); !s) {
      return std::fprintf(stderr, "uno_soak: frame %d: %s\n", k, s.error().message.c_str()), 1;
    }
    window_cpu_s += cpu_seconds() - start;
    if ((k + 1) % o.sample_every == 0) {
      curve.push_back({k + 1, sample_process(), 1e3 * window_cpu_s / o.sample_every});
      window_cpu_s = 0;
    }
  }
  if (Status s = (*odometry)->finish(watch); !s)
    return std::fprintf(stderr, "uno_soak: %s\n", s.error().message.c_str()), 1;
  std::printf("uno_soak: %s %dx%d, %d frames (ping-pong over %zu), threads %d, sampled every %d frames\n",
              o.profile.c_str(), o.width, o.height, o.frames, images->size(), o.threads, o.sample_every);
  if (o.blackout.enabled())
    std::printf("blackouts: %d black frames closing every %d frames\n", o.blackout.frames, o.blackout.every);
  std::printf("%s\n", (*odometry)->summary().c_str());
  return report(curve, watch.summary(), (*odometry)->stats()) ? 0 : 1;
}

}  // namespace
}  // namespace uno::soak

int main(int argc, char** argv) {
  uno::soak::Options options;
  if (!uno::soak::parse_options(argc, argv, options)) {
    std::fprintf(stderr,
                 "usage: uno_soak [--frames N] [--profile car|drone|handheld] [--width W] [--height H] [--threads T] "
                 "[--sample-every K] [--blackout-every P --blackout-frames B]   (N >= 4 K, B < P)\n");
    return 2;
  }
  return uno::soak::run(options);
}
