// WindowBundle: runs the back-end's bundle adjustment over the keyframe
// window and writes the result back into the front-end's state.
//
// Landmarks are the tracks that still carry a point and that two or more
// window keyframes observed; the oldest of those keyframes hosts the
// landmark (its bearing there is the anchor, the inverse depth the unknown).
// Tracks that died are not in the problem: the front-end keeps no map beyond
// what it can see, and a landmark nobody tracks any more cannot correct the
// newest pose. After the solve the refined keyframe poses go back into the
// window, the refined points into the tracks, and the track origins that sit
// on a window keyframe move with it (later triangulations use them).
//
// Three steps, so that the solve can run on the back-end's stage thread
// (pipeline/stage_worker.hpp) while the front-end tracks the next frame:
//   prepare(window, tracks)  front-end thread: copies what the solve needs
//                            into the problem (poses, bearings, inverse depths)
//   run()                    any thread: solves the problem; reads and
//                            writes nothing but the problem and the solver
//   apply(window, tracks)    front-end thread, before anything reads the
//                            window's poses or the tracks' points again: writes
//                            the result back. Tracks are matched by id, so
//                            tracks lost (and compacted away) in between are
//                            simply skipped; the window must not have changed.
// optimise() does the three in a row.
//
// Sliding: when the window is full the oldest keyframe leaves. By default
// its information is dropped: the next solves re-host its landmarks in
// their next keyframe and hold the new oldest and widest keyframes at their
// estimates. With options.marginalise, marginalise_oldest() first folds
// the landmarks it hosts (with their sightings in the window) and the prior
// it already carries into a Schur prior on the keyframes that stay
// (backend/marginal_prior.hpp), which every later solve adds; those
// landmarks stay in the window too, re-hosted, so their later sightings
// count twice (the approximation VINS-Mono also makes), and the prior is
// linearised once, at the estimate the keyframe left with (no first-
// estimate Jacobians). The affine depth maps are not marginalised.
//
// Depth prior: a landmark whose host keyframe has an affine map and a prior
// sample at the landmark's pixel gets a depth-prior residual, and that
// keyframe's (A, B) become unknowns; samples the current map already
// disagrees with (beyond kPriorGateSigmas) stay out, since the prior
// residual is not robustified. Without samples the problem is exactly the
// triangulation-only one.
//
// Pair graph (options.graph, OdometryConfig::graph): prepare() selects the
// window's pairs (pair_selection.hpp) and adds each kept pair's relative-pose
// edge from the pose expert (pair_edges.hpp); chain selects none, so the
// problem is the one without a graph, bit for bit. The expert and the
// scorer run in prepare(), on the front-end thread, as the initialiser's
// expert does: they are never used from two threads.
// Photometric term (options.terms photometric or both, with the keyframes'
// images, vo/keyframe_images.hpp): each window keyframe hosts its selected
// pixels, their inverse depth started from the nearest tracked landmark in
// that keyframe (image distance), and the adjuster warps them into the
// other keyframes. With terms = photometric the tracks' observations (and
// depth priors) stay out: the landmarks then only follow their hosts.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "backend/bundle_adjuster.hpp"
#include "backend/bundle_problem.hpp"
#include "experts/pose_expert.hpp"
#include "pipeline/stage_worker.hpp"
#include "uno/odometry_config.hpp"
#include "vo/keyframe_images.hpp"
#include "vo/keyframe_window.hpp"
#include "vo/pair_edges.hpp"
#include "vo/pair_features.hpp"
#include "vo/pair_scorer.hpp"
#include "vo/track_set.hpp"

namespace uno {

static_assert(kWindowKeyframes <= kMaxWindowKeyframes, "the front-end's window must fit the back-end's capacity");

// Samples whose relative depth error under the keyframe's affine map exceeds
// this many robust sigmas of its fit are left out (occlusion edges, sky).
constexpr double kPriorGateSigmas = 3.0;
// Floor of the relative depth sigma the prior weight is computed from: an
// exact fit would otherwise give an unbounded weight.
constexpr double kMinPriorSigmaRel = 0.02;

struct WindowBundleOptions {
  BundleAdjusterOptions adjuster;
  // Reprojection noise in normalised units (1 px / fx), against which the
  // prior's inverse-depth noise is balanced.
  double pixel_sigma_norm = 0.002;
  // Multiplies the balanced depth-prior weight (0: priors off).
  double prior_weight = 1.0;
  // A keyframe leaving the window is marginalised (marginalise_oldest).
  bool marginalise = false;
  // Which pairs get a relative-pose edge, and how (see above).
  GraphPolicy graph = GraphPolicy::kChain;
  int graph_samples = 1;
  std::uint64_t graph_seed = 0;  // with the pair's frame indices: the vote's and the expert's seeds
  PairEdgeOptions edges;
  // The data terms (uno/odometry_config.hpp).
  WindowTerms terms = WindowTerms::kReprojection;
  // beta of the geometric term (OdometryConfig::geometric_weight; 0: off).
  double geometric_weight = 0.0;
};

struct WindowBundleReport {
  bool solved = false;
  int landmarks = 0;
  int priors = 0;  // landmarks with a depth-prior residual
  int observations = 0;
  int pairs = 0;              // pairs the graph kept
  int edges = 0;              // of those, with a relative-pose edge
  int pairs_no_answer = 0;    // the expert had no answer
  int pairs_gated = 0;        // the answer disagreed with the window beyond the gate
  std::int64_t graph_ns = 0;  // wall time of the selection and the experts in prepare() (statistics only)
  int iterations = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  std::int64_t solve_ns = 0;  // wall time of run() (statistics only: no decision reads it)
  int photometric_points = 0;  // with a residual at level 0
  BundleTermCosts final_terms;
  std::int64_t solve_cpu_ns = 0;  // CPU time of run() on the thread that ran it
};

class WindowBundle final : public pipeline::StageJob {
 public:
  // Allocates the problem and the solver's scratch once (both are large
  // fixed-capacity objects).
  // max_tracks: the most tracks a window keyframe holds (the pair edges'
  // correspondence buffers).
  void configure(const WindowBundleOptions& options, int max_tracks = kMaxWindowLandmarks);
  // The pair graph's expert, scorer and the expert's features (not owned;
  // must outlive this object). Without an expert no pair gets an edge; the
  // gumbel policy keeps nothing without a scorer; without features the
  // expert sees the tracks alone.
  void set_graph(PoseExpert* expert, PairScorer* scorer, PairFeatures* features = nullptr) {
    expert_ = expert;
    scorer_ = scorer;
    features_ = features;
  }
  // The keyframes' images and the camera of the photometric term (not
  // owned; nullptr: no photometric term).
  void set_images(const KeyframeImages* images, const Camera* camera) {
    images_ = images;
    camera_ = camera;
  }

  WindowBundleReport optimise(KeyframeWindow& window, TrackSet& tracks);

  // False: nothing to solve (too small a window, no landmark); run() and
  // apply() must then not be called.
  bool prepare(const KeyframeWindow& window, const TrackSet& tracks);
  void run() override;
  WindowBundleReport apply(KeyframeWindow& window, TrackSet& tracks) const;

  // Before the window's oldest keyframe leaves (front-end thread, no solve
  // in flight): folds the terms that leave with it (the landmarks it hosts
  // and the prior it carries) into a prior on the keyframes that stay,
  // which the next solves add (only when options.marginalise; a no-op
  // otherwise). reset_prior() when the window restarts.
  void marginalise_oldest(const KeyframeWindow& window, const TrackSet& tracks);
  void reset_prior() { prior_.num_blocks = 0; }

 private:
  // host_only >= 0: only the landmarks that keyframe hosts, without depth priors.
  int add_landmarks(const KeyframeWindow& window, const TrackSet& tracks, int host_only = -1);
  void add_keyframes(const KeyframeWindow& window);
  void add_pair_edges(const KeyframeWindow& window);
  // Copies prior_ into the problem with the window's keyframe indices; false
  // (no prior attached) when a block's keyframe is not in the window.
  bool attach_prior(const KeyframeWindow& window);
  void add_prior(const WindowKeyframe& host, float sample, BundleLandmark* landmark) const;
  // The geometric residual of observation o in keyframe k (sample: the prior there).
  void add_geometric(const KeyframeWindow& window, int host, int k, float sample, int o);
  void write_back(KeyframeWindow& window, TrackSet& tracks) const;
  bool photometric() const { return options_.terms != WindowTerms::kReprojection && images_ != nullptr; }
  bool reprojection() const { return options_.terms != WindowTerms::kPhotometric; }
  // The images and the photometric points of every window keyframe stored.
  void add_photometric_points(const KeyframeWindow& window, const TrackSet& tracks);
  // Keyframe k's tracked landmarks as (bearing, inverse depth) into seeds_; returns how many.
  int collect_depth_seeds(const KeyframeWindow& window, const TrackSet& tracks, int k);

  std::unique_ptr<BundleProblem> problem_;
  std::unique_ptr<BundleAdjuster> adjuster_;
  // Track id of each problem landmark (ascending: added in track order).
  std::unique_ptr<std::uint32_t[]> landmark_track_id_;
  WindowBundleOptions options_;
  WindowBundleReport report_;  // of the problem prepared last
  MarginalPrior prior_;        // blocks keyed by frame_index
  PairEdges pair_edges_;
  PoseExpert* expert_ = nullptr;
  PairScorer* scorer_ = nullptr;
  PairFeatures* features_ = nullptr;
  const KeyframeImages* images_ = nullptr;
  const Camera* camera_ = nullptr;
  struct DepthSeed {
    Vec2 xy;
    double inv_depth_per_m;
  };
  std::vector<DepthSeed> seeds_;  // one keyframe's, sized in configure()
};

}  // namespace uno
