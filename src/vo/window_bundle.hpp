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
// Depth prior: a landmark whose host keyframe has an affine map and a prior
// sample at the landmark's pixel gets a depth-prior residual, and that
// keyframe's (A, B) become unknowns; samples the current map already
// disagrees with (beyond kPriorGateSigmas) stay out, since the prior
// residual is not robustified. Without samples the problem is exactly the
// triangulation-only one.
#pragma once

#include <cstdint>
#include <memory>

#include "backend/bundle_adjuster.hpp"
#include "backend/bundle_problem.hpp"
#include "pipeline/stage_worker.hpp"
#include "vo/keyframe_window.hpp"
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
};

struct WindowBundleReport {
  bool solved = false;
  int landmarks = 0;
  int priors = 0;  // landmarks with a depth-prior residual
  int observations = 0;
  int iterations = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
  std::int64_t solve_ns = 0;  // wall time of run() (statistics only: no decision reads it)
};

class WindowBundle final : public pipeline::StageJob {
 public:
  // Allocates the problem and the solver's scratch once (both are large
  // fixed-capacity objects).
  void configure(const WindowBundleOptions& options);

  WindowBundleReport optimise(KeyframeWindow& window, TrackSet& tracks);

  // False: nothing to solve (too small a window, no landmark); run() and
  // apply() must then not be called.
  bool prepare(const KeyframeWindow& window, const TrackSet& tracks);
  void run() override;
  WindowBundleReport apply(KeyframeWindow& window, TrackSet& tracks) const;

 private:
  int add_landmarks(const KeyframeWindow& window, const TrackSet& tracks);
  void add_prior(const WindowKeyframe& host, float sample, BundleLandmark* landmark) const;
  void write_back(KeyframeWindow& window, TrackSet& tracks) const;

  std::unique_ptr<BundleProblem> problem_;
  std::unique_ptr<BundleAdjuster> adjuster_;
  // Track id of each problem landmark (ascending: added in track order).
  std::unique_ptr<std::uint32_t[]> landmark_track_id_;
  WindowBundleOptions options_;
  WindowBundleReport report_;  // of the problem prepared last
};

}  // namespace uno
