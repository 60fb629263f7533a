// Internals of run_pipeline shared by its inline and threaded forms.
#pragma once

#include <cstdint>
#include <optional>

#include "pipeline/latency_histogram.hpp"
#include "pipeline/pipeline.hpp"
#include "pipeline/stage_clock.hpp"

namespace uno::pipeline {

// The final sink seen through the output stage's instruments: per-write
// latency, and end-to-end latency from the capture start of the frame being
// processed (set by the VO stage before each frame).
class TimedSink final : public PoseSink {
 public:
  TimedSink(PoseSink& sink, PipelineLatency& latency) : sink_(sink), latency_(latency) {}
  void set_capture_start_ns(std::int64_t t_ns) { capture_start_ns_ = t_ns; }
  Status write(const PoseEstimate& estimate) override {
    const std::int64_t start_ns = stage_now_ns();
    Status status = sink_.write(estimate);
    const std::int64_t end_ns = stage_now_ns();
    latency_.output.record(end_ns - start_ns);
    latency_.end_to_end.record(end_ns - capture_start_ns_);
    return status;
  }
  Status flush() override { return sink_.flush(); }

 private:
  PoseSink& sink_;
  PipelineLatency& latency_;
  std::int64_t capture_start_ns_ = 0;
};

// Frames the run may still read (max_frames, else the source's own count).
inline bool may_read_more(const PipelineOptions& options, std::uint64_t frames_read) {
  return !options.max_frames || frames_read < *options.max_frames;
}

// The next frame for either form of the run, or nullopt when the run reads
// no more: max_frames reached, the clean end of the stream, or an input
// failure (kept in the report: the frames before it are processed and the
// run still ends cleanly).
inline std::optional<Frame> read_next_frame(FrameSource& source, const PipelineOptions& options,
                                            PipelineReport& report) {
  if (!may_read_more(options, report.frames_read)) return std::nullopt;
  if (options.stop_requested != nullptr && options.stop_requested->load(std::memory_order_acquire)) {
    report.stopped = true;
    return std::nullopt;
  }
  auto frame = source.next();
  if (!frame) {
    report.input_failure = frame.error();
    return std::nullopt;
  }
  if (!frame->has_value()) return std::nullopt;
  ++report.frames_read;
  return **frame;
}

inline void notify_stage_start(const PipelineOptions& options, Stage stage) {
  if (options.stage_hook != nullptr) options.stage_hook->on_stage_start(stage);
}

Result<PipelineReport> run_inline(FrameSource& source, FrameProcessor& processor, PoseSink& sink,
                                  const PipelineOptions& options);
Result<PipelineReport> run_threaded(FrameSource& source, FrameProcessor& processor, PoseSink& sink,
                                    const PipelineOptions& options, int threads);

}  // namespace uno::pipeline
