// PairEdges: the relative-pose edge of one kept window pair (pair_selection.hpp)
// for the window bundle adjustment: a PoseExpert's estimate of T_j_i from the
// correspondences the two keyframes share (the tracks both observed), with
// an information matrix from the expert's own confidence.
//
// Information, balanced against the reprojection terms the way the depth
// prior is (bundle_problem.hpp: those enter with unit weight in normalised
// units, so an edge term with sigma s enters as (sigma_n / s)^2, sigma_n the
// image noise):
//   rotation     from n inliers of noise sigma_n: sigma_phi = sigma_n / sqrt(n),
//                so I_phi = n;
//   translation  the expert's t is a unit direction. Its angular sigma is
//                sigma_n / (sqrt(n) * parallax), parallax the inliers'
//                median ray angle (the flow a direction error moves). The
//                edge's translation is that direction at the norm the window
//                has now, |t_j_i| of the current estimate, and its
//                information is n * parallax^2 / |t_j_i|^2 across the
//                direction only (I - u u^T): the edge turns and bends the
//                window but leaves its scale, along u, to the landmarks and
//                the gauge. A rotation-only answer carries no translation
//                information.
// Both are multiplied by `weight` (< 1: the model ignores the rotation /
// translation ambiguity of a narrow field of view and that the landmarks
// already count the same tracks once). An edge whose residual at the
// current estimate exceeds gate_chi2 under that information (before the
// weight) is left out: the edge is not robustified, so a wrong decomposition
// must not enter.
//
// The expert runs on the thread that prepares the solve (the front-end); the
// buffers are sized in configure(), build() allocates nothing.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>

#include "backend/bundle_problem.hpp"
#include "experts/pose_expert.hpp"
#include "vo/keyframe_window.hpp"
#include "vo/pair_scorer.hpp"

namespace uno {

struct PairEdgeOptions {
  double pixel_sigma_norm = 0.002;  // sigma_n: 1 px / fx
  double weight = 1.0;
  // 99.9 % of chi-square with 6 degrees of freedom.
  double gate_chi2 = 22.5;
};

// Why a pair has no edge, or that it has one (counted per run).
enum class PairEdgeOutcome { kEdge, kNoAnswer, kGated };

// The balanced information, (sigma_n / sigma)^2, of an answered hypothesis on
// r = (rho, phi) (see above), before the weight; zero for a failed one.
// translation_norm: |t_j_i| of the current estimate.
Mat6 pair_edge_information(const PoseHypothesis& hypothesis, double translation_norm);

class PairEdges {
 public:
  // max_tracks: most tracks one keyframe of the window holds.
  void configure(const PairEdgeOptions& options, int max_tracks);

  // What the expert gets beside the tracks (ExpertInput's seed and features).
  struct ExpertExtras {
    std::uint64_t seed = 0;
    const void* features = nullptr;
  };
  // The edge of `pair` against the problem's current keyframe poses (the
  // window's, in slot order), or why there is none.
  PairEdgeOutcome build(const KeyframeWindow& window, const BundleProblem& problem, const WindowPair& pair,
                        PoseExpert& expert, const ExpertExtras& extras, RelativePoseEdge* edge);

 private:
  // The tracks both keyframes observed, into xy_i_ / xy_j_; their count.
  int shared_correspondences(const KeyframeWindow& window, const WindowPair& pair);

  PairEdgeOptions options_;
  int max_tracks_ = 0;
  std::unique_ptr<Vec2[]> xy_i_;
  std::unique_ptr<Vec2[]> xy_j_;
  std::unique_ptr<std::uint8_t[]> inlier_mask_;
};

}  // namespace uno
