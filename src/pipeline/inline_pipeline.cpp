// --threads 1: capture, VO and output in the calling thread, frame by frame.
// The frame is processed where the source left it (no slot, no copy).
#include "pipeline/pipeline_stages.hpp"

namespace uno::pipeline {

Result<PipelineReport> run_inline(FrameSource& source, FrameProcessor& processor, PoseSink& sink,
                                  const PipelineOptions& options) {
  PipelineReport report;
  report.threads = 1;
  report.mode = source.mode();
  TimedSink timed(sink, report.latency);
  notify_stage_start(options, Stage::kCapture);
  for (;;) {
    const std::int64_t capture_start_ns = stage_now_ns();
    const std::optional<Frame> frame = read_next_frame(source, options, report);
    if (!frame) break;
    const std::int64_t vo_start_ns = stage_now_ns();
    report.latency.capture.record(vo_start_ns - capture_start_ns);
    timed.set_capture_start_ns(capture_start_ns);
    UNO_TRY(processor.process(*frame, timed));
    report.latency.vo.record(stage_now_ns() - vo_start_ns);
    ++report.frames_processed;
  }
  UNO_TRY(processor.finish(timed));
  UNO_TRY(timed.flush());
  return report;
}

}  // namespace uno::pipeline
