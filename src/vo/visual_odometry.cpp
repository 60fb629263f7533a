#include "vo/visual_odometry.hpp"

#include <cstdio>

#include "core/prng.hpp"
#include "vo/landmark_triangulation.hpp"
#include "vo/vo_params.hpp"

namespace uno {

Status VisualOdometry::configure(const OdometryConfig& config, StageThreadHook* thread_hook) {
  config_ = config;
  const int n = config.max_features;
  PnpParams pnp;
  pnp.inlier_threshold_norm = px_to_norm(vo_params::kPnpThresholdPx);
  pnp.min_inliers = vo_params::kPnpMinInliers;
  pnp.huber_delta_norm = px_to_norm(vo_params::kPnpHuberPx);
  UNO_TRY(tracker_.configure(config, pnp, &times_));
  UNO_TRY(moe_.configure(model_, config, camera_.width(), camera_.height(), camera_.intrinsics().fx, n));
  if (moe_.active() && expert_ == &geometric_expert_) expert_ = moe_.expert();
  if (pair_scorer_ == nullptr) pair_scorer_ = moe_.pair_scorer();

  ExpertConfig expert;
  expert.max_points = n;
  expert.inlier_threshold_norm = px_to_norm(vo_params::kRelativePoseThresholdPx);
  expert.min_inliers = vo_params::kInitMinInliers;
  expert.min_parallax_deg = vo_params::kInitMinParallaxFadingDeg;
  UNO_TRY(initialiser_.configure(*expert_, expert, pnp));
  UNO_TRY(pending_.configure(n, pnp, config.ransac_seed));

  tracks_.configure(n);
  kept_tracks_.configure(n);
  ground_.configure(n);
  keyframes_.configure(n, tracker_.grid_cells());
  fitter_.configure(depth_prior_, n, config.depth_prior_one_map, config.depth_prior_map_blend);
  WindowBundleOptions bundle;
  bundle.adjuster.huber_delta_norm = px_to_norm(vo_params::kBundleHuberPx);
  bundle.pixel_sigma_norm = px_to_norm(vo_params::kPriorPixelSigmaPx);
  bundle.prior_weight = config.depth_prior_weight;
  bundle.marginalise = config.marginalise_keyframes;
  if (config.graph == GraphPolicy::kGumbel && pair_scorer_ == nullptr) {
    return usage_error("'graph: gumbel' needs a graph scorer (a model with the graph network)");
  }
  bundle.graph = config.graph;
  bundle.graph_samples = config.graph_samples;
  bundle.graph_seed = config.ransac_seed;
  bundle.edges.pixel_sigma_norm = px_to_norm(vo_params::kPriorPixelSigmaPx);
  bundle.edges.weight = vo_params::kPairEdgeWeight;
  backend_.set_graph(expert_, pair_scorer_, moe_.pair_features());
  bundle.terms = config.backend;
  bundle.geometric_weight = config.geometric_weight;
  // alpha times the weight that balances an intensity error of
  // kPhotometricSigma against a reprojection error of 1 px.
  const double balance = px_to_norm(vo_params::kPhotometricPixelSigmaPx) / vo_params::kPhotometricSigma;
  bundle.adjuster.photometric_weight = config.photometric_weight * balance * balance;
  bundle.adjuster.brightness_prior_weight = bundle.adjuster.photometric_weight * vo_params::kBrightnessPriorPixels;
  bundle.adjuster.photometric_reference_pixel_sigma_norm = px_to_norm(vo_params::kPhotometricPixelSigmaPx);
  bundle.adjuster.photometric_reference_sigma = vo_params::kPhotometricSigma;
  return backend_.configure(config, bundle, n, /*with_samples=*/depth_prior_ != nullptr, camera_, thread_hook, &times_);
}

std::uint64_t VisualOdometry::seed(std::uint64_t frame_index) const {
  return Prng::mix(config_.ransac_seed, frame_index);
}

Status VisualOdometry::process(const Frame& frame, PoseSink& sink) {
  if (frame.image.width != camera_.width() || frame.image.height != camera_.height()) {
    return input_error("frame " + std::to_string(frame.index) + ": image is " + std::to_string(frame.image.width) +
                       "x" + std::to_string(frame.image.height) + ", the camera is calibrated for " +
                       std::to_string(camera_.width()) + "x" + std::to_string(camera_.height()));
  }
  ++stats_.frames;
  UNO_TRY(moe_.encode(frame));
  PoseOutput out(sink, stats_);
  const SE3 T_cam_world_pred = motion_.predict().inverse();
  const bool tracking = phase_ == Phase::kTracking;
  const bool skip = skips(tracker_.build(frame.image));
  if (!skip) {
    // While tracking, the frame is kept only once its pose is found.
    if (tracking) kept_tracks_.copy_from(tracks_);
    tracker_.track(tracks_, tracking ? &T_cam_world_pred : nullptr, predicted_run_);
    if (!tracking) {
      tracker_.commit();
      predicted_run_ = 0;
    }
  }
  UNO_TRY(collect_bundle(out));

  Status s = ok_status();
  switch (phase_) {
    case Phase::kWaitingForReference: s = start_reference(frame, SE3::identity(), out); break;
    case Phase::kInitialising: s = skip ? wait_for_parallax(frame, out) : initialise(frame, out); break;
    case Phase::kTracking: s = skip ? predict_frame(frame, out) : track(frame, out); break;
  }
  moe_.end_frame(tracks_, frame.index, predicted_run_ == 0);
  return s;
}

void VisualOdometry::detect(std::uint64_t frame_index, const SE3& T_world_cam) {
  TrackOrigin origin;
  origin.frame_index = frame_index;
  origin.T_world_cam = T_world_cam;
  if (tracker_.detect(tracks_, origin)) ++stats_.degraded;
}

Status VisualOdometry::start_reference(const Frame& frame, const SE3& T_world_cam, PoseOutput& out) {
  const bool recovered = initialiser_.recovering();
  tracks_.clear();
  backend_.clear();
  pending_.clear();
  detect(frame.index, T_world_cam);
  backend_.store_reference(frame.index, tracker_.pyramid());
  initialiser_.start_reference(frame.index, T_world_cam, tracks_.size());
  moe_.hold_reference();
  phase_ = Phase::kInitialising;
  // A placeholder until a map is built from it (start_tracking).
  return out.emit_placeholder(frame.index, frame.t_ns,
                              recovered ? TrackingState::kRecovered : TrackingState::kInitialising, T_world_cam);
}

// An unusable frame while the initialisation waits: the tracks stay at the
// last frame, and so will its pose (by PnP on them once the map exists),
// rather than the blur or the blackout ending the reference's tracks.
Status VisualOdometry::wait_for_parallax(const Frame& frame, PoseOutput& out) {
  ++predicted_run_;
  if (pending_.full()) UNO_TRY(pending_.flush(kMaxPendingFrames - 1, initialiser_, out));
  pending_.push(frame, initialiser_.R_ref_cam(), tracks_);
  return ok_status();
}

Status VisualOdometry::initialise(const Frame& frame, PoseOutput& out) {
  if (initialiser_.reference_fading(tracks_.size())) {
    // The reference is fading out of view before giving parallax: what we
    // know of the frames since is their rotation. Start over from here.
    UNO_TRY(pending_.flush(0, initialiser_, out));
    return start_reference(frame, initialiser_.pose_by_rotation(initialiser_.R_ref_cam(), frame.index), out);
  }
  bool has_baseline = false;
  {
    const ScopedStageTimer timer(&times_, VoStage::kInitialisation);
    has_baseline = initialiser_.propose(tracks_, frame.index, seed(frame.index), moe_.reference_pair());
  }
  // A recovery with a depth prior reads it at the tracks now, for the scale.
  if (has_baseline && fitter_.has_recovery_map()) {
    const ScopedStageTimer timer(&times_, VoStage::kDepthPrior);
    UNO_TRY(fitter_.sample(frame, tracks_));
  }
  if (has_baseline && initialiser_.initialise_map(tracks_, frame.index, fitter_, motion_)) {
    return start_tracking(frame, out);
  }
  if (pending_.full()) UNO_TRY(pending_.flush(kMaxPendingFrames - 1, initialiser_, out));
  pending_.push(frame, initialiser_.R_ref_cam(), tracks_);
  return ok_status();
}

// The map exists: the window starts at the reference, the frames that
// waited get their poses, and the initialisation frame is the first keyframe.
Status VisualOdometry::start_tracking(const Frame& frame, PoseOutput& out) {
  backend_.restart(initialiser_.reference_keyframe(), tracks_.ids(), initialiser_.reference_xy(tracks_.size()));
  out.confirm_reference();
  UNO_TRY(pending_.pose_all(tracks_, initialiser_.T_world_ref(), motion_, out));
  phase_ = Phase::kTracking;
  const TrackingState state = initialiser_.recovering() ? TrackingState::kRecovered : TrackingState::kTracking;
  initialiser_.end_recovery();
  keyframes_.mark(frame.index, tracks_.points());
  UNO_TRY(add_keyframe(frame, motion_.last()));
  return emit_frame(frame, state, motion_.last(), true, out);
}

// Not for a reference (it has no tracks to wait), and only for so many frames in a row.
bool VisualOdometry::skips(FrameVerdict verdict) const {
  return phase_ != Phase::kWaitingForReference && verdict == FrameVerdict::kUnusable &&
         predicted_run_ < vo_params::kMaxPredictedFrames;
}

// The frame is not tracked: the motion model's pose, and its velocity
// carries on to the next frame.
Status VisualOdometry::predict_frame(const Frame& frame, PoseOutput& out) {
  if (predicted_run_ == 0) {
    T_world_tracked_ = motion_.last();
    tracked_index_ = motion_.last_index();
  }
  const SE3 T_world_pred = fill_pose(frame.index);
  motion_.advance(T_world_pred, frame.index);
  ++predicted_run_;
  predicted_ranges_.add(frame.index);
  return emit_frame(frame, TrackingState::kPredicted, T_world_pred, false, out);
}

// With a model and `learned_fill`, where the gate picks a learned expert
// for (last tracked frame, this one) the frame goes where that expert puts
// it, at the motion model's speed; otherwise constant velocity.
SE3 VisualOdometry::fill_pose(std::uint64_t frame_index) {
  const SE3 T_world_pred = motion_.predict();
  if (!config_.learned_fill || frame_index <= tracked_index_) return T_world_pred;
  const moe::MoeDecision* decision = moe_.gate_untracked_frame(frame_index, seed(frame_index));
  const double length_m = motion_.last_step_m().norm() * static_cast<double>(frame_index - tracked_index_);
  const std::optional<SE3> filled = moe_.learned_fill(decision, T_world_tracked_, length_m);
  return filled ? *filled : T_world_pred;
}

Status VisualOdometry::track(const Frame& frame, PoseOutput& out) {
  const SE3 T_world_pred = motion_.predict();
  std::optional<SE3> located = tracker_.locate(tracks_, T_world_pred, seed(frame.index));
  const bool relocalised = !located && predicted_run_ > 0 && (located = relocalise(T_world_pred, frame.index));
  const moe::MoeDecision* decision = moe_.gate_frame_pair(tracks_, frame.index, seed(frame.index));
  if (!located) return track_failed(frame, T_world_pred, decision, out);
  tracker_.commit();
  if (relocalised || failed_run_ > 0) ++stats_.relocalisations;
  const SE3 T_world_cam = *located;
  moe_.record(decision, motion_.last().inverse() * T_world_cam);
  if (predicted_run_ > 0) {
    motion_.advance_over_gap(T_world_tracked_, T_world_cam, predicted_run_ + 1, frame.index);
  } else {
    motion_.advance(T_world_cam, frame.index);
  }
  predicted_run_ = failed_run_ = 0;
  {
    const ScopedStageTimer timer(&times_, VoStage::kTriangulation);
    triangulate_new_points(tracks_, T_world_cam, px_to_norm(vo_params::kTriangulationMaxReprojPx));
  }

  // New tracks start only at keyframes, so that every track's origin is a
  // window keyframe whose pose the bundle adjustment keeps up to date.
  const bool keyframe = keyframes_.wants_keyframe(tracks_, backend_.window(), frame.index, T_world_cam);
  if (keyframe) {
    // The tracks born here start from the unrefined pose; collecting the
    // window solve moves their origin with the keyframe.
    UNO_TRY(add_keyframe(frame, T_world_cam));
    detect(frame.index, T_world_cam);
    keyframes_.mark(frame.index, tracks_.points());
  }
  return emit_frame(frame, TrackingState::kTracking, T_world_cam, keyframe, out);
}

// After a gap the prediction may be what failed (a constant velocity held
// over many frames, through a turn): the tracks of the last tracked frame
// are searched again from the prediction moved by the image shift that
// matches them best, searched wider the longer the gap, and the pose is
// found by PnP (RANSAC when the refinement from the prediction fails)
// against their landmarks, so pose and scale continue.
std::optional<SE3> VisualOdometry::relocalise(const SE3& T_world_pred, std::uint64_t frame_index) {
  tracks_.copy_from(kept_tracks_);
  const int radius_px = vo_params::kRelocSearchBasePx + vo_params::kRelocSearchPerFramePx * predicted_run_;
  tracker_.track_searched(tracks_, T_world_pred.inverse(), predicted_run_, radius_px);
  return tracker_.locate(tracks_, T_world_pred, seed(frame_index) + 2);
}

// Right after a gap the tracks go back to the last tracked frame and wait
// there for the next frame, unless the gap is already long or the search
// kept too few landmarks to ever pose a frame (the view has moved on: a
// later frame would only be further away): then, and when the frame
// before was tracked (the map itself is lost), the odometry re-initialises.
Status VisualOdometry::track_failed(const Frame& frame, const SE3& T_world_pred, const moe::MoeDecision* decision,
                                    PoseOutput& out) {
  const bool hopeless = predicted_run_ > 0 && tracks_.points() < vo_params::kPnpMinInliers;
  if (predicted_run_ > 0 && !hopeless && failed_run_ < vo_params::kMaxFailedFrames &&
      predicted_run_ < vo_params::kMaxPredictedFrames) {
    tracks_.copy_from(kept_tracks_);
    ++failed_run_;
    return predict_frame(frame, out);
  }
  tracker_.commit();
  predicted_run_ = failed_run_ = 0;
  return track_lost(frame, T_world_pred, decision, out);
}

// The frame starts the new reference at the constant-velocity prediction,
// or, with a model, where the gate's learned expert puts it.
Status VisualOdometry::track_lost(const Frame& frame, const SE3& T_world_pred, const moe::MoeDecision* decision,
                                  PoseOutput& out) {
  const std::optional<SE3> seeded = moe_.learned_seed(decision, motion_.last(), motion_.last_step_m().norm());
  if (!seeded) {
    lose_tracking(motion_.last_step_m());
    return start_reference(frame, T_world_pred, out);
  }
  moe_.record(decision, motion_.last().inverse() * *seeded);
  lose_tracking(seeded->translation() - motion_.last().translation());
  return start_reference(frame, *seeded, out);
}

void VisualOdometry::lose_tracking(const Vec3& step_m) {
  ++stats_.reinitialisations;
  initialiser_.lose(step_m);
  fitter_.remember_for_recovery(backend_.window());
}

Status VisualOdometry::add_keyframe(const Frame& frame, const SE3& T_world_cam) {
  WindowKeyframe keyframe;
  keyframe.frame_index = frame.index;
  keyframe.T_world_cam = T_world_cam;
  std::span<const float> samples;
  // Only the window bundle adjustment uses the prior: without it, no decode.
  if (fitter_.active() && config_.bundle_adjustment) {
    const ScopedStageTimer timer(&times_, VoStage::kDepthPrior);
    UNO_TRY(fitter_.sample(frame, tracks_));
    fitter_.fit_keyframe(tracks_, T_world_cam, &keyframe);
    samples = fitter_.samples(tracks_.size());
  }
  moe_.keep_keyframe();
  backend_.add_keyframe(keyframe, tracks_, samples, tracker_.pyramid());
  return ok_status();
}

// A keyframe whose window solve is in flight waits for it (collect_bundle).
Status VisualOdometry::emit_frame(const Frame& frame, TrackingState state, const SE3& T_world_cam, bool keyframe,
                                  PoseOutput& out) {
  if (backend_.hold(HeldKeyframe{frame.index, frame.t_ns, state, T_world_cam})) return ok_status();
  return out.emit(frame.index, frame.t_ns, state, T_world_cam, keyframe,
                  keyframe ? ground_height(frame.index, T_world_cam) : kNoGroundHeight);
}

// The held keyframe goes out with its refined pose; the motion model
// continues from that pose with the same velocity.
Status VisualOdometry::collect_bundle(PoseOutput& out) {
  bool refined = false;
  const std::optional<HeldKeyframe> held = backend_.collect(tracks_, &refined);
  if (!held) return ok_status();
  if (refined) motion_.correct_last(held->T_world_cam);
  return out.emit(held->index, held->t_ns, held->state, held->T_world_cam, true,
                  ground_height(held->index, held->T_world_cam));
}

// Its own draws (seed + 1): RANSAC's stream for the frame is untouched.
double VisualOdometry::ground_height(std::uint64_t frame_index, const SE3& T_world_cam) {
  return ground_.camera_height(tracks_, T_world_cam, seed(frame_index) + 1);
}

Status VisualOdometry::finish(PoseSink& sink) {
  PoseOutput out(sink, stats_);
  UNO_TRY(collect_bundle(out));
  return pending_.flush(0, initialiser_, out);
}

// ", F frame(s) tracked, P frame(s) predicted only (frames ...) (warning: more than 10 % of the frames),
// R re-localisation(s), X exposure jump(s) compensated"; the warning only past kPredictedShareWarning.
std::string VisualOdometry::gap_summary() const {
  char line[160];
  std::snprintf(line, sizeof line, ", %llu frame(s) tracked, %llu frame(s) predicted only",
                static_cast<unsigned long long>(stats_.estimated), static_cast<unsigned long long>(stats_.predicted));
  std::string text = line;
  if (stats_.predicted > 0) {
    text.append(" (frames ").append(predicted_ranges_.describe()).append(")");
  }
  if (predicted_share_exceeded(stats_)) {
    std::snprintf(line, sizeof line, " (warning: more than %.0f %% of the frames)", 100.0 * kPredictedShareWarning);
    text += line;
  }
  std::snprintf(line, sizeof line, ", %llu re-localisation(s), %d exposure jump(s) compensated",
                static_cast<unsigned long long>(stats_.relocalisations), tracker_.exposure_compensations());
  return text + line;
}

std::string VisualOdometry::summary() const {
  char line[256];
  std::snprintf(line, sizeof line,
                "tracking: %llu re-initialisation(s), %d frame(s) with rotation-only poses (no parallax), %d planar "
                "(homography) initialisation(s), %d window bundle adjustment(s)",
                static_cast<unsigned long long>(stats_.reinitialisations), initialiser_.rotation_only_frames(),
                initialiser_.homography_inits(), backend_.solves());
  std::string text = line + gap_summary() + backend_.timing_summary() + backend_.graph_summary() +
                     backend_.terms_summary();
  if (moe_.active()) {
    std::snprintf(line, sizeof line,
                  ", %llu lost frame(s) seeded by a learned expert, %llu untracked frame(s) posed by a learned expert",
                  static_cast<unsigned long long>(moe_.usage().learned_seeds()),
                  static_cast<unsigned long long>(moe_.usage().learned_fills()));
    text += line;
  }
  if (depth_prior_ == nullptr) return text;
  std::snprintf(line, sizeof line, ", depth prior fitted on %d keyframe(s)", fitter_.fitted_keyframes());
  return text + line;
}

}  // namespace uno
