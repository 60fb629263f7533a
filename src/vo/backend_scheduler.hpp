// BackendScheduler: the keyframe window and its bundle adjustment on the
// back-end stage. A keyframe's window solve is handed to the back-end (its
// own thread from --threads 4 on, else run at once) and collected while the
// next frame is processed: after that frame's pyramid and KLT tracking,
// before its PnP. The keyframe's pose is emitted then, refined. The
// collection point is fixed, so the output is the same at every thread
// count; what the lag changes is only KLT's start guesses for the frame
// after a keyframe (predicted from the unrefined pose).
#pragma once

#include <cstdint>
#include <optional>
#include <span>
#include <string>

#include "pipeline/latency_histogram.hpp"
#include "pipeline/stage_thread_hook.hpp"
#include "pipeline/stage_worker.hpp"
#include "uno/camera/camera.hpp"
#include "uno/odometry_config.hpp"
#include "uno/pose_estimate.hpp"
#include "vo/keyframe_images.hpp"
#include "vo/keyframe_window.hpp"
#include "vo/stage_times.hpp"
#include "vo/track_set.hpp"
#include "vo/window_bundle.hpp"

namespace uno {

// A keyframe whose window solve is in flight, emitted when it is collected.
struct HeldKeyframe {
  std::uint64_t index = 0;
  TimeNs t_ns = 0;
  TrackingState state = TrackingState::kTracking;
  SE3 T_world_cam;
};

class BackendScheduler {
 public:
  // camera: not owned, outlives this object (the photometric term maps
  // bearings into the keyframes' images with it).
  Status configure(const OdometryConfig& config, const WindowBundleOptions& options, int max_tracks, bool with_samples,
                   const Camera& camera, StageThreadHook* thread_hook, StageTimes* times = nullptr);

  // The window pair graph's expert, scorer and features (WindowBundle::set_graph).
  void set_graph(PoseExpert* expert, PairScorer* scorer, PairFeatures* features = nullptr) {
    bundle_.set_graph(expert, scorer, features);
  }

  const KeyframeWindow& window() const { return window_; }
  // Empties the window (a new reference frame).
  void clear();
  // The window restarts with the reference frame (every track began there)
  // and grows with each keyframe from the initialisation frame on.
  void restart(const WindowKeyframe& reference, std::span<const std::uint32_t> ids, std::span<const Vec2> xy_ref);
  // Adds the keyframe with the tracks' current positions (the oldest
  // keyframe leaves when the window is full) and hands the window's solve
  // to the back-end stage.
  // pyramid: the keyframe's, kept for the photometric term when it is on.
  void add_keyframe(const WindowKeyframe& keyframe, const TrackSet& tracks, std::span<const float> samples,
                    const ImagePyramid& pyramid);
  // A reference frame's pyramid, kept for when the window restarts with it.
  void store_reference(std::uint64_t frame_index, const ImagePyramid& pyramid);

  // While a solve is in flight, holds the keyframe for collect() and
  // returns true; false: nothing in flight, the caller emits it now.
  bool hold(const HeldKeyframe& keyframe);
  // Waits for a solve in flight and writes it back (poses, points, track
  // origins); returns the held keyframe, with its refined pose when the
  // solve succeeded (refined), or nullopt when nothing was in flight.
  std::optional<HeldKeyframe> collect(TrackSet& tracks, bool* refined);

  int solves() const { return solves_; }
  // " (back-end thread|inline: solve ms p50/p99/max ..., front-end waited ...)", "" before any solve.
  std::string timing_summary() const;
  // ", graph dense: E edges of P kept pairs (...), graph ms p50/p99/max ...", "" with the chain graph.
  std::string graph_summary() const;
  // ", window terms: ... (mean final cost per solve: ...)", "" before any solve.
  std::string terms_summary() const;

 private:
  bool bundle_adjustment_ = true;
  GraphPolicy graph_ = GraphPolicy::kChain;
  WindowTerms terms_ = WindowTerms::kReprojection;
  const Camera* camera_ = nullptr;
  StageTimes* times_ = nullptr;  // not owned: the solves' thread CPU time
  KeyframeWindow window_;
  KeyframeImages images_;
  // Sums of the solves' final costs by term, for the summary.
  double reprojection_cost_sum_ = 0.0;
  double prior_cost_sum_ = 0.0;
  double photometric_cost_sum_ = 0.0;
  double geometric_cost_sum_ = 0.0;
  long photometric_points_sum_ = 0;
  WindowBundle bundle_;
  // After bundle_: destroyed first, so its thread is joined before the job goes.
  pipeline::StageWorker worker_;
  HeldKeyframe held_;
  pipeline::LatencyHistogram solve_ns_;  // per window solve, on whichever thread ran it
  pipeline::LatencyHistogram wait_ns_;   // the front-end waiting to collect a solve
  pipeline::LatencyHistogram graph_ns_;  // pair selection and experts, per prepared solve (front-end)
  int solves_ = 0;
  WindowBundleReport graph_totals_;  // pairs, edges, no_answer, gated summed over the prepared solves
};

}  // namespace uno
