// --threads 2 and 3: capture runs in the calling thread, VO (and output, at
// 3 threads) in workers, linked by SlotChannels.
//
// Shutdown is in-band: each stage ends by pushing kEndOfStream downstream,
// so a stage never has to poll a flag to know the stream is over. A failed
// stage keeps draining its input (returning slots) until the end marker,
// so no upstream stage can be left waiting on a slot; it raises `stop` so
// that capture reads no more frames.
#include <atomic>
#include <memory>
#include <optional>
#include <system_error>
#include <thread>

#include "pipeline/pipeline_capacity.hpp"
#include "pipeline/pipeline_stages.hpp"
#include "pipeline/slot_channel.hpp"
#include "uno/image.hpp"

namespace uno::pipeline {
namespace {

struct FrameSlot {
  Image image;
  std::uint64_t index = 0;
  TimeNs t_ns = 0;
  std::int64_t capture_start_ns = 0;

  Frame frame() const { return {index, t_ns, image.view()}; }
};

struct PoseSlot {
  PoseEstimate estimate;
  std::int64_t capture_start_ns = 0;
};

using FrameChannel = SlotChannel<FrameSlot, kFrameSlots, kFrameRingCapacity>;
using PoseChannel = SlotChannel<PoseSlot, kPoseSlots, kPoseRingCapacity>;

// Everything the stages share; allocated once per run. Each member is
// written by one stage; the others read it after joining, except the atomics.
struct StagedRun {
  FrameChannel frames;
  PoseChannel poses;
  std::atomic<bool> stop{false};            // a later stage failed: capture stops reading
  std::atomic<bool> output_failed{false};   // the output stage failed: VO stops emitting
  std::optional<Error> vo_error;            // VO thread's
  std::optional<Error> output_error;        // output thread's
  std::uint64_t frames_processed = 0;       // VO thread's
  PipelineLatency vo_latency;               // VO thread's (vo; output + end-to-end at 2 threads)
  PipelineLatency output_latency;           // output thread's (output + end-to-end at 3 threads)
};

// The VO stage's sink at 3 threads: hands each estimate to the output stage
// through a pose slot.
class ChannelSink final : public PoseSink {
 public:
  explicit ChannelSink(StagedRun& run) : run_(run) {}
  void set_capture_start_ns(std::int64_t t_ns) { capture_start_ns_ = t_ns; }
  Status write(const PoseEstimate& estimate) override {
    if (run_.output_failed.load(std::memory_order_acquire)) return runtime_error("pipeline: output stage stopped");
    const SlotIndex index = run_.poses.free_ring().pop_wait();
    run_.poses.slot(index) = {estimate, capture_start_ns_};
    run_.poses.filled_ring().push_wait(index);
    return ok_status();
  }
  Status flush() override { return ok_status(); }  // the output stage flushes at the end of the stream

 private:
  StagedRun& run_;
  std::int64_t capture_start_ns_ = 0;
};

// ---- capture (calling thread) ----

// A slot to fill. Replay waits for VO to return one; live never waits: with
// every slot queued it takes back the oldest queued frame (dropped).
SlotIndex acquire_frame_slot(StagedRun& run, SourceMode mode, std::uint64_t& dropped) {
  if (mode == SourceMode::kReplay) return run.frames.free_ring().pop_wait();
  if (auto free = run.frames.free_ring().try_pop()) return *free;
  if (auto oldest = run.frames.filled_ring().try_drop_oldest()) {
    ++dropped;
    return *oldest;
  }
  // Unreachable with kFrameSlots >= 2 (VO holds one slot at most, so a slot
  // is free or queued); waiting for VO's slot is the safe answer regardless.
  return run.frames.free_ring().pop_wait();
}

void capture_stage(FrameSource& source, const PipelineOptions& options, StagedRun& run, PipelineReport& report) {
  const SourceMode mode = source.mode();
  while (!run.stop.load(std::memory_order_acquire)) {
    const std::int64_t capture_start_ns = stage_now_ns();
    const std::optional<Frame> frame = read_next_frame(source, options, report);
    if (!frame) break;
    const std::int64_t wait_start_ns = stage_now_ns();
    const SlotIndex index = acquire_frame_slot(run, mode, report.frames_dropped);
    const std::int64_t copy_start_ns = stage_now_ns();
    FrameSlot& slot = run.frames.slot(index);
    slot.image.assign(frame->image);  // the one copy of the pixels; no allocation within the reserve
    slot.index = frame->index;
    slot.t_ns = frame->t_ns;
    slot.capture_start_ns = capture_start_ns;
    run.frames.filled_ring().push_wait(index);
    const std::int64_t end_ns = stage_now_ns();
    report.latency.slot_wait.record(copy_start_ns - wait_start_ns);
    report.latency.capture.record((wait_start_ns - capture_start_ns) + (end_ns - copy_start_ns));
  }
  run.frames.filled_ring().push_wait(kEndOfStream);
}

// ---- VO (worker) ----

template <typename Sink>
void vo_stage(FrameProcessor& processor, Sink& sink, StagedRun& run) {
  auto fail = [&run](const Error& error) {
    run.vo_error = error;
    run.stop.store(true, std::memory_order_release);
  };
  for (;;) {
    const SlotIndex index = run.frames.filled_ring().pop_wait();
    if (index == kEndOfStream) break;
    if (!run.vo_error) {
      const FrameSlot& slot = run.frames.slot(index);
      sink.set_capture_start_ns(slot.capture_start_ns);
      const std::int64_t start_ns = stage_now_ns();
      Status status = processor.process(slot.frame(), sink);
      run.vo_latency.vo.record(stage_now_ns() - start_ns);
      if (status) ++run.frames_processed;
      else fail(status.error());
    }
    run.frames.free_ring().push_wait(index);
  }
  if (!run.vo_error) {
    if (Status status = processor.finish(sink); !status) fail(status.error());
  }
}

// ---- output (worker, 3 threads) ----

void output_stage(PoseSink& final_sink, StagedRun& run) {
  for (;;) {
    const SlotIndex index = run.poses.filled_ring().pop_wait();
    if (index == kEndOfStream) break;
    if (!run.output_error) {
      const PoseSlot& slot = run.poses.slot(index);
      const std::int64_t start_ns = stage_now_ns();
      Status status = final_sink.write(slot.estimate);
      const std::int64_t end_ns = stage_now_ns();
      run.output_latency.output.record(end_ns - start_ns);
      run.output_latency.end_to_end.record(end_ns - slot.capture_start_ns);
      if (!status) {
        run.output_error = status.error();
        run.output_failed.store(true, std::memory_order_release);
        run.stop.store(true, std::memory_order_release);
      }
    }
    run.poses.free_ring().push_wait(index);
  }
  if (!run.output_error) {
    if (Status status = final_sink.flush(); !status) run.output_error = status.error();
  }
}

// Reserves every frame slot for the camera's image size, so that copying a
// frame in never allocates.
void reserve_frame_slots(StagedRun& run, const Camera& camera) {
  const std::size_t pixels = static_cast<std::size_t>(camera.width()) * static_cast<std::size_t>(camera.height());
  for (std::size_t i = 0; i < kFrameSlots; ++i) run.frames.slot(static_cast<SlotIndex>(i)).image.reserve(pixels);
}

// The workers: VO alone (its sink times the final sink), or VO and output.
Status start_workers(FrameProcessor& processor, PoseSink& sink, StagedRun& run, const PipelineOptions& options,
                     int threads, TimedSink& timed, ChannelSink& channel, std::thread& vo, std::thread& output) {
  try {
    if (threads == 2) {
      vo = std::thread([&] {
        notify_stage_start(options, Stage::kVo);
        vo_stage(processor, timed, run);
        if (!run.vo_error) {
          if (Status status = timed.flush(); !status) run.output_error = status.error();
        }
      });
      return ok_status();
    }
    output = std::thread([&sink, &run, &options] {
      notify_stage_start(options, Stage::kOutput);
      output_stage(sink, run);
    });
    vo = std::thread([&] {
      notify_stage_start(options, Stage::kVo);
      vo_stage(processor, channel, run);
      run.poses.filled_ring().push_wait(kEndOfStream);
    });
    return ok_status();
  } catch (const std::system_error& e) {
    // Setting up, not per frame: the only exception uno catches, turned
    // into a value at once.
    return runtime_error(std::string("pipeline: cannot start a stage thread (") + e.what() + ")");
  }
}

void merge_latency(PipelineLatency& into, const PipelineLatency& vo, const PipelineLatency& output, int threads) {
  into.vo = vo.vo;
  into.output = threads == 2 ? vo.output : output.output;
  into.end_to_end = threads == 2 ? vo.end_to_end : output.end_to_end;
}

}  // namespace

Result<PipelineReport> run_threaded(FrameSource& source, FrameProcessor& processor, PoseSink& sink,
                                    const PipelineOptions& options, int threads) {
  auto run = std::make_unique<StagedRun>();
  reserve_frame_slots(*run, source.camera());
  PipelineReport report;
  report.threads = threads;
  report.mode = source.mode();
  TimedSink timed(sink, run->vo_latency);
  ChannelSink channel(*run);
  std::thread vo;
  std::thread output;
  if (Status started = start_workers(processor, sink, *run, options, threads, timed, channel, vo, output); !started) {
    if (output.joinable()) {
      run->poses.filled_ring().push_wait(kEndOfStream);
      output.join();
    }
    return started.error();
  }
  notify_stage_start(options, Stage::kCapture);
  capture_stage(source, options, *run, report);
  vo.join();
  if (output.joinable()) output.join();

  if (run->output_error) return *run->output_error;
  if (run->vo_error) return *run->vo_error;
  report.frames_processed = run->frames_processed;
  merge_latency(report.latency, run->vo_latency, run->output_latency, threads);
  return report;
}

}  // namespace uno::pipeline
