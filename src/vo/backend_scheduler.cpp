#include "vo/backend_scheduler.hpp"

#include <cstdio>

#include "pipeline/pipeline_capacity.hpp"
#include "pipeline/pipeline_latency.hpp"
#include "pipeline/stage_clock.hpp"

namespace uno {

Status BackendScheduler::configure(const OdometryConfig& config, const WindowBundleOptions& options, int max_tracks,
                                   bool with_samples, StageThreadHook* thread_hook, StageTimes* times) {
  times_ = times;
  bundle_adjustment_ = config.bundle_adjustment;
  window_.configure(max_tracks, with_samples);
  bundle_.configure(options);
  return worker_.start(bundle_, config.threads >= pipeline::kBackendStageThreads, thread_hook);
}

void BackendScheduler::clear() {
  window_.clear();
  bundle_.reset_prior();
}

void BackendScheduler::restart(const WindowKeyframe& reference, std::span<const std::uint32_t> ids,
                               std::span<const Vec2> xy_ref) {
  clear();
  window_.push(reference, ids, xy_ref);
}

void BackendScheduler::add_keyframe(const WindowKeyframe& keyframe, const TrackSet& tracks,
                                    std::span<const float> samples) {
  if (window_.full()) {
    // No solve is in flight here: the frame's collect() came before tracking.
    if (bundle_adjustment_) bundle_.marginalise_oldest(window_, tracks);
    window_.pop_front();
  }
  window_.push(keyframe, tracks.ids(), tracks.xy_norm(), samples);
  if (!bundle_adjustment_ || window_.size() < 3) return;
  if (bundle_.prepare(window_, tracks)) worker_.submit();
}

bool BackendScheduler::hold(const HeldKeyframe& keyframe) {
  if (!worker_.in_flight()) return false;
  held_ = keyframe;
  return true;
}

std::optional<HeldKeyframe> BackendScheduler::collect(TrackSet& tracks, bool* refined) {
  *refined = false;
  if (!worker_.in_flight()) return std::nullopt;
  const std::int64_t wait_start_ns = pipeline::stage_now_ns();
  worker_.wait();
  wait_ns_.record(pipeline::stage_now_ns() - wait_start_ns);
  const WindowBundleReport report = bundle_.apply(window_, tracks);
  solve_ns_.record(report.solve_ns);
  if (times_ != nullptr) times_->record(VoStage::kBundleSolve, report.solve_cpu_ns);
  if (report.solved) {
    ++solves_;
    held_.T_world_cam = window_.record(window_.size() - 1).T_world_cam;
    *refined = true;
  }
  return held_;
}

std::string BackendScheduler::timing_summary() const {
  if (solve_ns_.count() == 0) return "";
  char line[256];
  std::snprintf(line, sizeof line, " (back-end %s: solve ms p50/p99/max %s, front-end waited %s)",
                worker_.threaded() ? "thread" : "inline", pipeline::latency_ms_triple(solve_ns_).c_str(),
                pipeline::latency_ms_triple(wait_ns_).c_str());
  return line;
}

}  // namespace uno
