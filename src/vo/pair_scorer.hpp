// PairScorer: what the gumbel graph policy asks of the learned sparse graph
// Phi (UNO.md section 3): a keep logit for one pair of the keyframe window;
// the pair is kept when the logit is > 0 (the Gumbel-Softmax's noise-free
// limit) or, with graph_samples > 1, when most seeded Gumbel draws keep it
// (vo/pair_selection.hpp). graph_pair_scorer.hpp implements it with the
// model's graph network on the encoder's outputs; tests hand in doubles.
//
// Called on the front-end thread while a window solve is prepared, in a
// fixed pair order; keep_logit must not allocate or throw and must be a
// pure function of the pair and of what the scorer was fed before (same
// bits at every thread count).
#pragma once

#include <cstdint>

namespace uno {

// One pair of the window: slots index the window oldest first (slot_i <
// slot_j); the frame indices name the same two keyframes.
struct WindowPair {
  int slot_i = 0;
  int slot_j = 0;
  std::uint64_t frame_i = 0;
  std::uint64_t frame_j = 0;
};

class PairScorer {
 public:
  virtual ~PairScorer() = default;
  // NaN (no opinion, e.g. a frame without features) drops the pair.
  virtual float keep_logit(const WindowPair& pair) = 0;
};

}  // namespace uno
