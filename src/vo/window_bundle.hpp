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
};

class WindowBundle {
 public:
  // Allocates the problem and the solver's scratch once (both are large
  // fixed-capacity objects).
  void configure(const WindowBundleOptions& options);

  WindowBundleReport optimise(KeyframeWindow& window, TrackSet& tracks);

 private:
  int add_landmarks(const KeyframeWindow& window, const TrackSet& tracks);
  void add_prior(const WindowKeyframe& host, float sample, BundleLandmark* landmark) const;
  void write_back(KeyframeWindow& window, TrackSet& tracks) const;

  std::unique_ptr<BundleProblem> problem_;
  std::unique_ptr<BundleAdjuster> adjuster_;
  // Track index of each problem landmark.
  std::unique_ptr<int[]> landmark_track_;
  WindowBundleOptions options_;
};

}  // namespace uno
