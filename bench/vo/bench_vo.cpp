// End-to-end monocular VO time per frame, single-threaded, through the
// public Odometry facade (front-end, geometric expert, PnP, triangulation,
// keyframes): what `uno run` spends per frame minus image decoding.
//
// Frames are decoded into memory before timing. 640x480: the project's
// synthetic drone and handheld sequences and, when the shared data is there,
// TartanAir P000 (640x480); 1241x376: the shared KITTI 06 and 01 clips.
// Creating the Odometry (all allocation) is outside the timed region.
#include <chrono>
#include <cstdint>
#include <ctime>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>

#include "bench_data.hpp"
#include "uno/image.hpp"
#include "uno/odometry.hpp"
#include "uno/pose_sink.hpp"
#include "uno/tools/dataset.hpp"
#include "uno/tools/synthetic.hpp"

namespace uno {
namespace {

struct RecordedFrame {
  Image image;
  TimeNs t_ns = 0;
};

struct Recording {
  std::optional<Camera> camera;
  std::vector<RecordedFrame> frames;
  std::string label;
};

Status record_all(FrameSource& source, Recording* out) {
  out->camera = source.camera();
  out->label = source.describe();
  for (;;) {
    auto next = source.next();
    if (!next.ok()) return next.error();
    const std::optional<Frame>& frame = *next;
    if (!frame) return ok_status();
    RecordedFrame copy;
    copy.t_ns = frame->t_ns;
    copy.image.assign(frame->image);
    out->frames.push_back(std::move(copy));
  }
}

Recording synthetic(MotionProfile profile) {
  Recording recording;
  SyntheticConfig config;
  config.profile = profile;
  auto created = SyntheticSequence::create(config);
  if (created.ok()) (void)record_all(**created, &recording);
  return recording;
}

Recording shared(const char* sequence) {
  Recording recording;
  const std::filesystem::path dir = bench::data_dir() / sequence;
  if (!looks_like_dataset(dir.string())) return recording;
  auto dataset = open_dataset(dir.string());
  if (dataset.ok()) (void)record_all(*dataset->source, &recording);
  return recording;
}

class CountingSink final : public PoseSink {
 public:
  Status write(const PoseEstimate& estimate) override {
    with_pose += estimate.state != TrackingState::kNoEstimate ? 1 : 0;
    return ok_status();
  }
  Status flush() override { return ok_status(); }
  std::uint64_t with_pose = 0;
};

// One iteration replays the whole recording; the counters are per frame.
void run_recording(benchmark::State& state, const Recording& recording) {
  if (!recording.camera || recording.frames.empty()) return state.SkipWithError("sequence not available");
  const OdometryConfig config;  // defaults, threads = 1
  double wall_s = 0.0;
  double cpu_s = 0.0;
  std::uint64_t frames = 0;
  std::uint64_t with_pose = 0;
  for (auto _ : state) {
    state.PauseTiming();
    auto odometry = Odometry::create(*recording.camera, config);
    if (!odometry.ok()) return state.SkipWithError("Odometry::create failed");
    CountingSink sink;
    state.ResumeTiming();
    const auto wall_start = std::chrono::steady_clock::now();
    const std::clock_t cpu_start = std::clock();
    for (std::size_t i = 0; i < recording.frames.size(); ++i) {
      const Frame frame{i, recording.frames[i].t_ns, recording.frames[i].image.view()};
      if (!(*odometry)->process(frame, sink).ok()) return state.SkipWithError("process failed");
    }
    (void)(*odometry)->finish(sink);
    cpu_s += static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    wall_s += std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start).count();
    frames += recording.frames.size();
    with_pose += sink.with_pose;
  }
  // CPU time is what a loaded CI machine cannot inflate; the process is
  // single-threaded, so it is also the time a dedicated core would take.
  state.counters["cpu_ms_per_frame"] = 1e3 * cpu_s / static_cast<double>(frames);
  state.counters["wall_ms_per_frame"] = 1e3 * wall_s / static_cast<double>(frames);
  state.counters["posed_fraction"] = static_cast<double>(with_pose) / static_cast<double>(frames);
  state.SetLabel(recording.label + " " + std::to_string(recording.camera->width()) + "x" +
                 std::to_string(recording.camera->height()));
}

void BM_VoSyntheticDrone640x480(benchmark::State& state) {
  static const Recording recording = synthetic(MotionProfile::kDrone);
  run_recording(state, recording);
}
void BM_VoSyntheticHandheld640x480(benchmark::State& state) {
  static const Recording recording = synthetic(MotionProfile::kHandheld);
  run_recording(state, recording);
}
void BM_VoTartanAir640x480(benchmark::State& state) {
  static const Recording recording = shared("tartanair_P000_189");
  run_recording(state, recording);
}
void BM_VoKitti06_1241x376(benchmark::State& state) {
  static const Recording recording = shared("kitti06_0000_0050");
  run_recording(state, recording);
}
void BM_VoKitti01_1241x376(benchmark::State& state) {
  static const Recording recording = shared("kitti01_0000_0050");
  run_recording(state, recording);
}

BENCHMARK(BM_VoSyntheticDrone640x480)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_VoSyntheticHandheld640x480)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_VoTartanAir640x480)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_VoKitti06_1241x376)->Unit(benchmark::kMillisecond)->Iterations(3);
BENCHMARK(BM_VoKitti01_1241x376)->Unit(benchmark::kMillisecond)->Iterations(3);

}  // namespace
}  // namespace uno
