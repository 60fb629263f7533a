#include "measure.hpp"

#include <malloc.h>

#include <cstdio>
#include <string>

#include "accuracy.hpp"
#include "malloc_counter.hpp"
#include "forked_run.hpp"
#include "percentile.hpp"
#include "recording.hpp"
#include "replay.hpp"
#include "replay_pipeline.hpp"

namespace uno::bench {
namespace {

constexpr double kBytesPerMb = 1024.0 * 1024.0;
constexpr double kTailQuantile = 0.99;

RunMetrics failed(const std::string& message) {
  RunMetrics m;
  std::snprintf(m.error, sizeof m.error, "%s", message.c_str());
  return m;
}

Result<std::unique_ptr<pipeline::FrameProcessor>> make_pipeline(PipelineKind kind, const Camera& camera) {
  return kind == PipelineKind::kUno ? make_uno_pipeline(camera) : make_baseline_pipeline(camera);
}

void fill_timing(const Recording& recording, const ReplayMeasurement& r, RunMetrics* m) {
  m->cpu_ms_median = percentile(r.cpu_ms, 0.5);
  m->cpu_ms_p99 = percentile(r.cpu_ms, kTailQuantile);
  m->wall_ms_median = percentile(r.wall_ms, 0.5);
  m->wall_ms_p99 = percentile(r.wall_ms, kTailQuantile);
  m->duration_s = recording.duration_s();
  m->processing_wall_s = r.total_wall_s;
  m->realtime_factor = r.total_wall_s > 0 ? m->duration_s / r.total_wall_s : 0.0;
}

void fill_allocations(const ReplayMeasurement& r, RunMetrics* m) {
  m->allocations_counted = support::malloc_counter_active();
  m->allocations = r.allocations;
  m->counted_frames = r.counted_frames;
  m->allocations_per_frame =
      r.counted_frames > 0 ? static_cast<double>(r.allocations) / static_cast<double>(r.counted_frames) : 0.0;
}

}  // namespace

const char* to_string(PipelineKind kind) { return kind == PipelineKind::kUno ? "uno" : "opencv"; }

RunMetrics measure(const SequenceSpec& spec, PipelineKind kind, const MeasureOptions& options) {
  std::fprintf(stderr, "uno_bench: %s [%s]: decoding\n", spec.name.c_str(), to_string(kind));
  auto recording = load_recording(spec, options.max_frames);
  if (!recording.ok()) return failed(recording.error().message);
  // Hand the decoder's freed buffers back to the kernel, then restart the
  // peak mark: the peak then covers the frames and the pipeline, and
  // peak - start is what the pipeline itself made resident.
  malloc_trim(0);
  RunMetrics m;
  m.frames_mb = static_cast<double>(recording->pixel_bytes()) / kBytesPerMb;
  m.rss_start_mb = current_rss_mb();
  if (!reset_peak_rss()) std::fprintf(stderr, "uno_bench: cannot reset the peak RSS mark: peak includes decoding\n");
  auto created = make_pipeline(kind, *recording->camera);
  if (!created.ok()) return failed(created.error().message);
  std::fprintf(stderr, "uno_bench: %s [%s]: replaying %zu frames\n", spec.name.c_str(), to_string(kind),
               recording->frames());
  auto replayed = replay(*recording, **created, options.warmup_frames);
  if (!replayed.ok()) return failed(replayed.error().message);
  m.ok = true;
  m.frames = recording->frames();
  m.with_pose = replayed->estimate.size();
  m.width = recording->camera->width();
  m.height = recording->camera->height();
  fill_timing(*recording, *replayed, &m);
  fill_allocations(*replayed, &m);
  m.has_stages = uno_stage_profile(**created, &m.stages);
  if (recording->groundtruth) {
    evaluate_accuracy(replayed->estimate, *recording->groundtruth, &m);
  } else {
    std::snprintf(m.accuracy_note, sizeof m.accuracy_note, "no ground truth");
  }
  return m;
}

}  // namespace uno::bench
