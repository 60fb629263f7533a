#include "vo/window_bundle.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

#include "core/prng.hpp"
#include "pipeline/stage_clock.hpp"
#include "vo/pair_selection.hpp"
#include "vo/stage_times.hpp"

namespace uno {

void WindowBundle::configure(const WindowBundleOptions& options, int max_tracks) {
  options_ = options;
  pair_edges_.configure(options.edges, max_tracks);
  seeds_.resize(static_cast<std::size_t>(max_tracks));
  problem_ = std::make_unique<BundleProblem>();
  adjuster_ = std::make_unique<BundleAdjuster>(options.adjuster);
  landmark_track_id_ = std::make_unique<std::uint32_t[]>(static_cast<std::size_t>(kMaxWindowLandmarks));
}

WindowBundleReport WindowBundle::optimise(KeyframeWindow& window, TrackSet& tracks) {
  if (!prepare(window, tracks)) return report_;
  run();
  return apply(window, tracks);
}

bool WindowBundle::prepare(const KeyframeWindow& window, const TrackSet& tracks) {
  report_ = WindowBundleReport{};
  WindowBundleReport& report = report_;
  if (window.size() < 2) return false;
  BundleProblem& problem = *problem_;
  add_keyframes(window);
  // Gauge: the oldest keyframe is fixed by the adjuster; the monocular scale
  // is fixed by also holding the older keyframe farthest from it (never the
  // newest, whose pose is what the solve is for). The widest baseline makes
  // the gauge well-conditioned; a soft distance prior was measured to let
  // the scale creep by a fraction of a percent per solve.
  int widest = -1;
  double widest_m = 0.0;
  for (int k = 1; k + 1 < window.size(); ++k) {
    const double d = (window.record(k).T_world_cam.translation() - window.record(0).T_world_cam.translation()).norm();
    if (d > widest_m) {
      widest_m = d;
      widest = k;
    }
  }
  if (widest < 0) return false;  // all older keyframes share one centre: no scale to hold
  problem.keyframe(widest).pose_fixed = true;
  ScaleGauge gauge;  // both ends fixed: the adjuster's soft distance term stays off
  gauge.keyframe_a = 0;
  gauge.keyframe_b = widest;
  problem.set_scale_gauge(gauge);
  report.landmarks = add_landmarks(window, tracks);
  report.observations = problem.num_observations();
  if (options_.graph != GraphPolicy::kChain) add_pair_edges(window);
  if (photometric()) add_photometric_points(window, tracks);
  if (options_.marginalise) (void)attach_prior(window);
  // Only keyframes that host a prior get (A, B) unknowns: an affine map no
  // residual touches would make the system singular. A held map stays a
  // constant, so that the prior pins the landmarks' metric depths.
  for (int l = 0; l < problem.num_landmarks(); ++l) {
    if (!problem.landmark(l).has_prior()) continue;
    const int host = problem.landmark(l).host_keyframe;
    if (!window.record(host).affine_held) problem.keyframe(host).has_affine = true;
    ++report.priors;
  }
  return report.landmarks > 0;
}

void WindowBundle::add_keyframes(const KeyframeWindow& window) {
  BundleProblem& problem = *problem_;
  problem.clear();
  for (int k = 0; k < window.size(); ++k) {
    const WindowKeyframe& record = window.record(k);
    BundleKeyframe keyframe;
    keyframe.T_cam_world = record.T_world_cam.inverse();
    keyframe.affine_scale = record.affine_scale;
    keyframe.affine_shift_m = record.affine_shift_m;
    (void)problem.add_keyframe(keyframe);  // the window fits the problem (static_assert above)
  }
}

void WindowBundle::add_pair_edges(const KeyframeWindow& window) {
  if (expert_ == nullptr) return;
  const std::int64_t start_ns = pipeline::stage_now_ns();
  PairSelectionInput input;
  input.policy = options_.graph;
  input.samples = options_.graph_samples;
  input.seed = Prng::mix(options_.graph_seed, window.record(window.size() - 1).frame_index);
  input.scorer = scorer_;
  const PairSelection selection = select_pairs(window, input);
  for (int p = 0; p < selection.count; ++p) {
    const WindowPair& pair = selection.pairs[static_cast<std::size_t>(p)];
    RelativePoseEdge edge;
    const std::uint64_t seed = Prng::mix(Prng::mix(options_.graph_seed, pair.frame_i), pair.frame_j);
    const void* features = features_ != nullptr ? features_->pair_features(pair.frame_i, pair.frame_j) : nullptr;
    const PairEdgeOutcome outcome = pair_edges_.build(window, *problem_, pair, *expert_, {seed, features}, &edge);
    if (outcome == PairEdgeOutcome::kNoAnswer) ++report_.pairs_no_answer;
    if (outcome == PairEdgeOutcome::kGated) ++report_.pairs_gated;
    if (outcome == PairEdgeOutcome::kEdge && problem_->add_relative_pose_edge(edge).ok()) ++report_.edges;
  }
  report_.pairs = selection.count;
  report_.graph_ns = pipeline::stage_now_ns() - start_ns;
}

bool WindowBundle::attach_prior(const KeyframeWindow& window) {
  MarginalPrior& attached = problem_->marginal_prior();
  attached.num_blocks = 0;
  if (prior_.num_blocks == 0) return false;
  std::array<int, kMaxPriorBlocks> keyframe{};
  for (int b = 0; b < prior_.num_blocks; ++b) {
    int k = 0;
    while (k < window.size() && window.record(k).frame_index != prior_.frame_index[static_cast<std::size_t>(b)]) ++k;
    if (k == window.size()) return false;
    keyframe[static_cast<std::size_t>(b)] = k;
  }
  attached = prior_;
  attached.keyframe = keyframe;
  return true;
}

void WindowBundle::marginalise_oldest(const KeyframeWindow& window, const TrackSet& tracks) {
  if (!options_.marginalise) return;
  add_keyframes(window);
  BundleProblem& problem = *problem_;
  ScaleGauge no_gauge;
  no_gauge.keyframe_a = -1;
  problem.set_scale_gauge(no_gauge);
  (void)attach_prior(window);
  (void)add_landmarks(window, tracks, /*host_only=*/0);
  // prior_ was copied into the problem above, so it can take the result.
  if (!adjuster_->marginalize_first_keyframe(problem, &prior_)) return;  // it is left empty
  for (int b = 0; b < prior_.num_blocks; ++b)
    prior_.frame_index[static_cast<std::size_t>(b)] = window.record(prior_.keyframe[static_cast<std::size_t>(b)]).frame_index;
}

void WindowBundle::run() {
  const std::int64_t start_ns = pipeline::stage_now_ns();
  const std::int64_t start_cpu_ns = thread_cpu_now_ns();
  const BundleReport solved = adjuster_->solve(*problem_);
  report_.solve_ns = pipeline::stage_now_ns() - start_ns;
  report_.solve_cpu_ns = thread_cpu_now_ns() - start_cpu_ns;
  report_.iterations = solved.iterations;
  report_.initial_cost = solved.initial_cost;
  report_.final_cost = solved.final_cost;
  report_.final_terms = solved.final_terms;
  report_.photometric_points = solved.photometric_points;
  report_.solved = solved.ok && solved.final_cost <= solved.initial_cost;
}

WindowBundleReport WindowBundle::apply(KeyframeWindow& window, TrackSet& tracks) const {
  if (report_.solved) write_back(window, tracks);
  return report_;
}

// One pass over the tracks (ascending ids) with a cursor into each
// keyframe's ascending id list: a merge, O(keyframes * tracks).
int WindowBundle::add_landmarks(const KeyframeWindow& window, const TrackSet& tracks, int host_only) {
  BundleProblem& problem = *problem_;
  std::array<std::size_t, kWindowKeyframes> cursor{};
  std::array<int, kWindowKeyframes> seen_at{};  // index into the keyframe's list, -1: not seen
  for (int t = 0; t < tracks.size(); ++t) {
    const std::uint32_t id = tracks.id(t);
    int host = -1;
    int sightings = 0;
    for (int k = 0; k < window.size(); ++k) {
      const auto ids = window.ids(k);
      while (cursor[k] < ids.size() && ids[cursor[k]] < id) ++cursor[k];
      seen_at[k] = cursor[k] < ids.size() && ids[cursor[k]] == id ? static_cast<int>(cursor[k]) : -1;
      if (seen_at[k] < 0) continue;
      if (host < 0) host = k;
      ++sightings;
    }
    if (!tracks.has_point(t) || sightings < 2) continue;
    if (host_only >= 0 && host != host_only) continue;
    if (problem.num_observations() + sightings - 1 > kMaxWindowObservations) break;  // capacity: keep the rest as is
    const SE3& T_cam_host_world = problem.keyframe(host).T_cam_world;
    const double depth_m = (T_cam_host_world * tracks.p_world(t)).z();
    if (!(depth_m > 0.0)) continue;
    BundleLandmark landmark;
    landmark.host_keyframe = host;
    landmark.xy_host = window.xy_norm(host)[static_cast<std::size_t>(seen_at[host])];
    landmark.inv_depth_per_m = 1.0 / depth_m;
    const auto samples = window.samples(host);
    if (!samples.empty() && host_only < 0 && reprojection())
      add_prior(window.record(host), samples[static_cast<std::size_t>(seen_at[host])], &landmark);
    const Result<int> l = problem.add_landmark(landmark);
    if (!l.ok()) break;  // capacity: the remaining tracks stay as they are
    landmark_track_id_[static_cast<std::size_t>(*l)] = id;
    for (int k = host + 1; k < window.size() && (reprojection() || host_only >= 0); ++k) {
      if (seen_at[k] < 0) continue;
      const Result<int> o = problem.add_observation(*l, k, window.xy_norm(k)[static_cast<std::size_t>(seen_at[k])]);
      const auto samples_k = window.samples(k);
      if (o.ok() && !samples_k.empty() && landmark.has_prior())
        add_geometric(window, host, k, samples_k[static_cast<std::size_t>(seen_at[k])], *o);
    }
  }
  return problem.num_landmarks();
}

int WindowBundle::collect_depth_seeds(const KeyframeWindow& window, const TrackSet& tracks, int k) {
  const SE3& T_cam_world = problem_->keyframe(k).T_cam_world;
  const auto ids = window.ids(k);
  const auto xy = window.xy_norm(k);
  int n = 0;
  int t = 0;
  for (std::size_t i = 0; i < ids.size(); ++i) {  // both id lists ascend: a merge
    while (t < tracks.size() && tracks.id(t) < ids[i]) ++t;
    if (t == tracks.size()) break;
    if (tracks.id(t) != ids[i] || !tracks.has_point(t)) continue;
    const double depth_m = (T_cam_world * tracks.p_world(t)).z();
    if (!(depth_m > 0.0) || n >= static_cast<int>(seeds_.size())) continue;
    seeds_[static_cast<std::size_t>(n++)] = {xy[i], 1.0 / depth_m};
  }
  return n;
}

void WindowBundle::add_photometric_points(const KeyframeWindow& window, const TrackSet& tracks) {
  BundleProblem& problem = *problem_;
  problem.set_camera(camera_);
  for (int k = 0; k < window.size(); ++k) {
    const KeyframeImageSlot* slot = images_->find(window.record(k).frame_index);
    if (slot == nullptr) continue;
    problem.set_image(k, slot->image);
    const int n_seeds = collect_depth_seeds(window, tracks, k);
    if (n_seeds == 0) continue;
    for (int i = 0; i < slot->num_points; ++i) {
      const Vec2& xy = slot->xy[static_cast<std::size_t>(i)];
      int nearest = 0;
      double nearest_d2 = (seeds_[0].xy - xy).squaredNorm();
      for (int s = 1; s < n_seeds; ++s) {
        const double d2 = (seeds_[static_cast<std::size_t>(s)].xy - xy).squaredNorm();
        if (d2 < nearest_d2) {
          nearest_d2 = d2;
          nearest = s;
        }
      }
      PhotometricPoint point;
      point.host_keyframe = k;
      point.uv_host_px = slot->uv_px[static_cast<std::size_t>(i)];
      point.xy_host = xy;
      point.inv_depth_per_m = seeds_[static_cast<std::size_t>(nearest)].inv_depth_per_m;
      if (!problem.add_photometric_point(point).ok()) return;  // capacity: the budget is spent
    }
  }
}

// Weight: the prior's inverse-depth sigma is sigma_rel * inv_depth (a
// relative depth error), balanced against the reprojection noise as
// bundle_problem.hpp says: weight = (pixel_sigma / inv_depth_sigma)^2.
void WindowBundle::add_prior(const WindowKeyframe& host, float sample, BundleLandmark* landmark) const {
  if (!host.has_affine || !(sample > 0.0f) || !(options_.prior_weight > 0.0)) return;
  const double metric_m = host.affine_scale * static_cast<double>(sample) + host.affine_shift_m;
  if (!(metric_m > 0.0)) return;
  const double depth_m = 1.0 / landmark->inv_depth_per_m;
  const double sigma_rel = std::max(host.prior_sigma_rel, kMinPriorSigmaRel);
  if (std::abs(metric_m - depth_m) > kPriorGateSigmas * sigma_rel * depth_m) return;
  const double inv_depth_sigma = sigma_rel * landmark->inv_depth_per_m;
  const double balance = options_.pixel_sigma_norm / inv_depth_sigma;
  landmark->prior_depth = static_cast<double>(sample);
  landmark->prior_weight = options_.prior_weight * balance * balance;
}

// Weight: the normalised difference of two depths with relative sigma s
// each has sigma about s / sqrt(2); balanced as the prior against the
// reprojection noise, times beta.
void WindowBundle::add_geometric(const KeyframeWindow& window, int host, int k, float sample, int o) {
  const WindowKeyframe& h = window.record(host);
  if (!(options_.geometric_weight > 0.0) || !window.record(k).has_affine || !h.has_affine || !(sample > 0.0f)) return;
  const double sigma_rel = std::max(h.prior_sigma_rel, kMinPriorSigmaRel) / std::numbers::sqrt2;
  const double balance = options_.pixel_sigma_norm / sigma_rel;
  BundleObservation& ob = problem_->observation(o);
  ob.prior_depth = static_cast<double>(sample);
  ob.geometric_weight = options_.geometric_weight * balance * balance;
}

void WindowBundle::write_back(KeyframeWindow& window, TrackSet& tracks) const {
  const BundleProblem& problem = *problem_;
  for (int k = 0; k < window.size(); ++k) {
    WindowKeyframe& record = window.record(k);
    record.T_world_cam = problem.keyframe(k).T_cam_world.inverse();
    if (!problem.keyframe(k).has_affine) continue;
    record.affine_scale = problem.keyframe(k).affine_scale;
    record.affine_shift_m = problem.keyframe(k).affine_shift_m;
  }
  // Both id lists ascend: a merge finds the tracks still alive.
  int t = 0;
  for (int l = 0; l < problem.num_landmarks(); ++l) {
    const std::uint32_t id = landmark_track_id_[static_cast<std::size_t>(l)];
    while (t < tracks.size() && tracks.id(t) < id) ++t;
    if (t == tracks.size()) break;
    if (tracks.id(t) != id || !tracks.has_point(t)) continue;
    tracks.set_point(t, problem.landmark_point_world(l), tracks.point_parallax_deg(t));
  }
  for (int t = 0; t < tracks.size(); ++t) {
    TrackOrigin& origin = tracks.origin(t);
    for (int k = 0; k < window.size(); ++k) {
      if (window.record(k).frame_index == origin.frame_index) origin.T_world_cam = window.record(k).T_world_cam;
    }
  }
}

}  // namespace uno
