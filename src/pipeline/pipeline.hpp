// The staged real-time pipeline: capture -> VO (front-end, back-end) -> output.
//
//   --threads 1   every stage inline, in the calling thread
//   --threads 2   capture in the calling thread | VO + output in a worker
//   --threads 3   capture | VO | output, one thread each
//   --threads 4   as 3, and the VO's back-end (the window bundle
//                 adjustment) on a fourth (more: as 4); see
//                 vo/visual_odometry.hpp and pipeline/stage_worker.hpp
//
// Stages are linked by SlotChannels (lock-free SPSC rings of indices into
// slots allocated once at start-up): capture copies each frame into a free
// frame slot, the only copy of its pixels; VO reads it there and returns the
// slot. The mode comes from the source:
//   replay  capture waits for a free slot: nothing is ever dropped, and the
//           VO stage sees exactly the frames of --threads 1, in order, so
//           the trajectory is the same bytes whatever the thread count.
//   live    capture never waits: with every slot full it drops the OLDEST
//           unprocessed frame, and counts it.
#pragma once

#include <atomic>
#include <cstdint>
#include <optional>

#include "pipeline/frame_processor.hpp"
#include "pipeline/pipeline_latency.hpp"
#include "pipeline/stage_thread_hook.hpp"
#include "uno/frame_source.hpp"
#include "uno/pose_sink.hpp"
#include "uno/result.hpp"

namespace uno::pipeline {

struct PipelineOptions {
  int threads = 1;                          // stage threads, 1..kMaxStageThreads (more is clamped)
  std::optional<std::uint64_t> max_frames;  // stop after reading this many frames
  StageThreadHook* stage_hook = nullptr;    // e.g. real-time scheduling (platform/realtime)
  // Raised from outside (a SIGINT handler): capture reads no further frame;
  // the frames already read go through and the run ends as at the stream's end.
  const std::atomic<bool>* stop_requested = nullptr;
};

struct PipelineReport {
  int threads = 1;  // stage threads actually used
  SourceMode mode = SourceMode::kReplay;
  std::uint64_t frames_read = 0;       // frames the source delivered
  std::uint64_t frames_processed = 0;  // frames the VO stage ran on
  std::uint64_t frames_dropped = 0;    // live only: read, then dropped as stale
  bool stopped = false;                // ended by stop_requested, not by the source
  // The source failed part-way; every frame before it went through.
  std::optional<Error> input_failure;
  PipelineLatency latency;
};

// Runs the source to its end (or max_frames) through processor into sink,
// then processor.finish() and sink.flush(). A failure of the VO or output
// stage stops the run and is the result; a source failure is reported in
// the report, after the frames before it were processed and written.
Result<PipelineReport> run_pipeline(FrameSource& source, FrameProcessor& processor, PoseSink& sink,
                                    const PipelineOptions& options);

}  // namespace uno::pipeline
