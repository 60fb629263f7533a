#include "vo/graph_pair_scorer.hpp"

#include <algorithm>
#include <limits>

namespace uno {

bool GraphPairScorer::remember(std::uint64_t frame_index, std::span<const std::int8_t> descriptor,
                               std::span<const std::int8_t> state) {
  if (descriptor.size() != kScorerDescriptorBytes || state.size() != kScorerStateBytes) return false;
  Slot& slot = slots_[static_cast<std::size_t>(next_)];
  slot.used = true;
  slot.frame_index = frame_index;
  std::ranges::copy(descriptor, slot.descriptor.begin());
  std::ranges::copy(state, slot.state.begin());
  next_ = (next_ + 1) % kScorerSlots;
  return true;
}

void GraphPairScorer::clear() {
  for (Slot& slot : slots_) slot.used = false;
  next_ = 0;
}

const GraphPairScorer::Slot* GraphPairScorer::find(std::uint64_t frame_index) const {
  for (const Slot& slot : slots_) {
    if (slot.used && slot.frame_index == frame_index) return &slot;
  }
  return nullptr;
}

float GraphPairScorer::keep_logit(const WindowPair& pair) {
  const Slot* i = find(pair.frame_i);
  const Slot* j = find(pair.frame_j);
  if (i == nullptr || j == nullptr) return std::numeric_limits<float>::quiet_NaN();
  return scorer_.keep_logit(i->descriptor, j->descriptor, j->state);
}

}  // namespace uno
