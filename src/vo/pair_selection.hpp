// Pair selection: which pairs of the keyframe window get a relative-pose
// edge in the window bundle adjustment (OdometryConfig::graph).
//   chain   none. Consecutive keyframes are tied by the landmarks they share
//           (the reprojection terms), as the BA always was, so that chain
//           reproduces the trajectories without a graph bit for bit.
//   dense   every pair (i, j), i < j: n (n - 1) / 2 of a window of n.
//   gumbel  the pairs the PairScorer keeps: logit > 0 with one sample, or a
//           majority of `samples` seeded Gumbel draws (nn::keep_by_gumbel_vote,
//           the same bits on every platform).
// Pairs come oldest first, (0,1), (0,2), ..., (n-2,n-1); the draws are made
// in that order, from one Prng seeded per solve, so the result is a pure
// function of the window, the scorer and the seed.
#pragma once

#include <array>
#include <cstdint>

#include "backend/window_capacity.hpp"
#include "uno/odometry_config.hpp"
#include "vo/keyframe_window.hpp"
#include "vo/pair_scorer.hpp"

namespace uno {

// Every unordered pair of a full window.
constexpr int kMaxWindowPairs = kWindowKeyframes * (kWindowKeyframes - 1) / 2;
static_assert(kMaxWindowPairs <= kMaxRelativePoseEdges, "every kept pair must fit the problem's edge capacity");

struct PairSelection {
  std::array<WindowPair, kMaxWindowPairs> pairs{};
  int count = 0;
};

struct PairSelectionInput {
  GraphPolicy policy = GraphPolicy::kChain;
  int samples = 1;               // gumbel: Gumbel draws per pair (1: the noise-free limit)
  std::uint64_t seed = 0;        // gumbel with samples > 1
  PairScorer* scorer = nullptr;  // gumbel: required (no scorer: nothing is kept)
};

// The kept pairs of the window's keyframes.
PairSelection select_pairs(const KeyframeWindow& window, const PairSelectionInput& input);

}  // namespace uno
