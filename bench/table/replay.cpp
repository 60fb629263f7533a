#include "replay.hpp"

#include <chrono>
#include <ctime>

#include "malloc_counter.hpp"
#include "uno/pose_sink.hpp"

namespace uno::bench {
namespace {

// Appends into a trajectory reserved for every frame: never allocates.
class TrajectorySink final : public PoseSink {
 public:
  explicit TrajectorySink(Trajectory* out) : out_(out) {}
  Status write(const PoseEstimate& estimate) override {
    if (estimate.has_pose()) out_->push_back({estimate.t_ns, estimate.T_world_cam});
    return ok_status();
  }
  Status flush() override { return ok_status(); }

 private:
  Trajectory* out_;
};

double cpu_now_ms() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return 1e3 * static_cast<double>(ts.tv_sec) + 1e-6 * static_cast<double>(ts.tv_nsec);
}

using WallClock = std::chrono::steady_clock;

double elapsed_ms(WallClock::time_point since) {
  return std::chrono::duration<double, std::milli>(WallClock::now() - since).count();
}

}  // namespace

Result<ReplayMeasurement> replay(const Recording& recording, pipeline::FrameProcessor& processor, std::size_t warmup_frames) {
  ReplayMeasurement m;
  m.cpu_ms.reserve(recording.frames());
  m.wall_ms.reserve(recording.frames());
  m.estimate.reserve(recording.frames());
  TrajectorySink sink(&m.estimate);
  const std::uint64_t allocations_before = support::malloc_count();
  const auto replay_start = WallClock::now();
  for (std::size_t i = 0; i < recording.frames(); ++i) {
    const Frame frame = recording.frame(i);
    const bool counted = i >= warmup_frames;
    const double cpu_start_ms = cpu_now_ms();
    const auto wall_start = WallClock::now();
    support::set_malloc_counting(counted);
    const Status status = processor.process(frame, sink);
    support::set_malloc_counting(false);
    m.wall_ms.push_back(elapsed_ms(wall_start));
    m.cpu_ms.push_back(cpu_now_ms() - cpu_start_ms);
    if (!status.ok()) return status.error();
    m.counted_frames += counted ? 1 : 0;
  }
  UNO_TRY(processor.finish(sink));
  m.total_wall_s = 1e-3 * elapsed_ms(replay_start);
  m.allocations = support::malloc_count() - allocations_before;
  return m;
}

}  // namespace uno::bench
