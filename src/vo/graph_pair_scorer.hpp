// GraphPairScorer: the PairScorer of the gumbel pair graph on the model's
// graph network (nn::GraphScorer, UNO.md section 3): the keep logit of a
// window pair from the two keyframes' grid descriptors and the GRU state.
//
// The encoder runs once per frame elsewhere; whoever runs it hands each
// keyframe's outputs to remember() when the keyframe enters the window,
// before that keyframe's window solve is prepared (the front-end thread,
// like keep_logit). The state used for a pair is the newer keyframe's
// (H_j: the recurrence has seen both frames by then). The storage is fixed
// (kScorerSlots keyframes, the descriptor and state sizes of the network
// definition), so nothing allocates; the oldest remembered keyframe gives
// way to a new one.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "nn/networks/encoder.hpp"
#include "nn/networks/graph_runner.hpp"
#include "vo/keyframe_window.hpp"
#include "vo/pair_scorer.hpp"

namespace uno {

// The window's keyframes and one more (remembered before the oldest leaves).
constexpr int kScorerSlots = kWindowKeyframes + 1;
constexpr std::size_t kScorerDescriptorBytes = static_cast<std::size_t>(
    nn::networks::kDescriptorRows * nn::networks::kDescriptorCols * nn::networks::kFeatureChannels);
constexpr std::size_t kScorerStateBytes = static_cast<std::size_t>(nn::networks::kGruUnits);

class GraphPairScorer final : public PairScorer {
 public:
  // scorer: configured, not owned, outlives this object.
  explicit GraphPairScorer(nn::GraphScorer& scorer) : scorer_(scorer) {}

  // Copies the keyframe's encoder outputs; false (nothing kept) when their
  // sizes are not the network's.
  bool remember(std::uint64_t frame_index, std::span<const std::int8_t> descriptor, std::span<const std::int8_t> state);
  // Forgets every keyframe (a new map).
  void clear();

  // NaN when either keyframe was not remembered.
  float keep_logit(const WindowPair& pair) override;

 private:
  struct Slot {
    bool used = false;
    std::uint64_t frame_index = 0;
    std::array<std::int8_t, kScorerDescriptorBytes> descriptor{};
    std::array<std::int8_t, kScorerStateBytes> state{};
  };
  const Slot* find(std::uint64_t frame_index) const;

  nn::GraphScorer& scorer_;
  std::array<Slot, kScorerSlots> slots_{};
  int next_ = 0;  // the slot the next keyframe takes (round robin: the oldest)
};

}  // namespace uno
