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
#pragma once

#include <cstdint>
#include <memory>

#include "backend/bundle_adjuster.hpp"
#include "backend/bundle_problem.hpp"
#include "vo/keyframe_window.hpp"
#include "vo/track_set.hpp"

namespace uno {

static_assert(kWindowKeyframes <= kMaxWindowKeyframes, "the front-end's window must fit the back-end's capacity");

struct WindowBundleReport {
  bool solved = false;
  int landmarks = 0;
  int observations = 0;
  int iterations = 0;
  double initial_cost = 0.0;
  double final_cost = 0.0;
};

class WindowBundle {
 public:
  // Allocates the problem and the solver's scratch once (both are large
  // fixed-capacity objects).
  void configure(int max_tracks, const BundleAdjusterOptions& options);

  WindowBundleReport optimise(KeyframeWindow& window, TrackSet& tracks);

 private:
  int add_landmarks(const KeyframeWindow& window, const TrackSet& tracks);
  void write_back(KeyframeWindow& window, TrackSet& tracks) const;

  std::unique_ptr<BundleProblem> problem_;
  std::unique_ptr<BundleAdjuster> adjuster_;
  // Track index of each problem landmark.
  std::unique_ptr<int[]> landmark_track_;
  int max_tracks_ = 0;
};

}  // namespace uno
