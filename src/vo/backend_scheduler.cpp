#include "vo/backend_scheduler.hpp"

#include <algorithm>
#include <cstdio>

#include "pipeline/pipeline_capacity.hpp"
#include "pipeline/pipeline_latency.hpp"
#include "pipeline/stage_clock.hpp"

namespace uno {

Status BackendScheduler::configure(const OdometryConfig& config, const WindowBundleOptions& options, int max_tracks,
                                   bool with_samples, const Camera& camera, StageThreadHook* thread_hook,
                                   StageTimes* times) {
  times_ = times;
  bundle_adjustment_ = config.bundle_adjustment;
  graph_ = options.graph;
  terms_ = options.terms;
  camera_ = &camera;
  window_.configure(max_tracks, with_samples);
  const bool photometric = bundle_adjustment_ && terms_ != WindowTerms::kReprojection;
  UNO_TRY(images_.configure(camera.width(), camera.height(),
                            photometric ? std::min(config.pyramid_levels, kMaxPhotometricLevels) : 0));
  bundle_.configure(options, max_tracks);
  bundle_.set_images(&images_, &camera);
  return worker_.start(bundle_, config.threads >= pipeline::kBackendStageThreads, thread_hook);
}

void BackendScheduler::clear() {
  window_.clear();
  images_.clear();
  bundle_.reset_prior();
}

void BackendScheduler::restart(const WindowKeyframe& reference, std::span<const std::uint32_t> ids,
                               std::span<const Vec2> xy_ref) {
  clear();
  window_.push(reference, ids, xy_ref);
}

void BackendScheduler::store_reference(std::uint64_t frame_index, const ImagePyramid& pyramid) {
  images_.store(frame_index, pyramid, window_, *camera_);
}

void BackendScheduler::add_keyframe(const WindowKeyframe& keyframe, const TrackSet& tracks,
                                    std::span<const float> samples, const ImagePyramid& pyramid) {
  images_.store(keyframe.frame_index, pyramid, window_, *camera_);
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
  if (graph_ != GraphPolicy::kChain) {
    graph_ns_.record(report.graph_ns);
    graph_totals_.pairs += report.pairs;
    graph_totals_.edges += report.edges;
    graph_totals_.pairs_no_answer += report.pairs_no_answer;
    graph_totals_.pairs_gated += report.pairs_gated;
  }
  if (times_ != nullptr) times_->record(VoStage::kBundleSolve, report.solve_cpu_ns);
  if (report.solved) {
    ++solves_;
    reprojection_cost_sum_ += report.final_terms.reprojection;
    prior_cost_sum_ += report.final_terms.depth_prior;
    photometric_cost_sum_ += report.final_terms.photometric;
    geometric_cost_sum_ += report.final_terms.geometric;
    photometric_points_sum_ += report.photometric_points;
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

std::string BackendScheduler::terms_summary() const {
  if (solves_ == 0) return "";
  const double n = static_cast<double>(solves_);
  char line[256];
  if (terms_ == WindowTerms::kReprojection) {
    std::snprintf(line, sizeof line,
                  ", window terms: reprojection (mean final cost per solve: reprojection %.3g, depth prior %.3g)",
                  reprojection_cost_sum_ / n, prior_cost_sum_ / n);
  } else {
    std::snprintf(
        line, sizeof line,
        ", window terms: %s (mean final cost per solve: reprojection %.3g, depth prior %.3g, photometric %.3g "
        "over %.0f points)",
        to_string(terms_), reprojection_cost_sum_ / n, prior_cost_sum_ / n, photometric_cost_sum_ / n,
        static_cast<double>(photometric_points_sum_) / n);
  }
  std::string text = line;
  if (geometric_cost_sum_ > 0.0) {  // geometric_weight > 0 with a depth prior
    std::snprintf(line, sizeof line, " + geometric (mean final cost %.3g)", geometric_cost_sum_ / n);
    text += line;
  }
  return text;
}

}  // namespace uno

namespace uno {

std::string BackendScheduler::graph_summary() const {
  if (graph_ == GraphPolicy::kChain) return "";
  char line[256];
  std::snprintf(line, sizeof line,
                ", graph %s: %d edge(s) of %d kept pair(s) (%d without an expert answer, %d gated), graph ms "
                "p50/p99/max %s",
                to_string(graph_), graph_totals_.edges, graph_totals_.pairs, graph_totals_.pairs_no_answer,
                graph_totals_.pairs_gated, graph_ns_.count() ? pipeline::latency_ms_triple(graph_ns_).c_str() : "-");
  return line;
}

}  // namespace uno
