#include "vo/pair_selection.hpp"

#include "core/prng.hpp"
#include "nn/networks/graph_runner.hpp"

namespace uno {

PairSelection select_pairs(const KeyframeWindow& window, const PairSelectionInput& input) {
  PairSelection selection;
  if (input.policy == GraphPolicy::kChain) return selection;
  if (input.policy == GraphPolicy::kGumbel && input.scorer == nullptr) return selection;
  Prng prng(input.seed);
  const int n = window.size();
  for (int i = 0; i + 1 < n; ++i) {
    for (int j = i + 1; j < n; ++j) {
      const WindowPair pair{i, j, window.record(i).frame_index, window.record(j).frame_index};
      // NaN compares false in the vote: a pair without a logit is dropped.
      if (input.policy == GraphPolicy::kGumbel &&
          !nn::keep_by_gumbel_vote(input.scorer->keep_logit(pair), input.samples, prng)) {
        continue;
      }
      if (selection.count == kMaxWindowPairs) return selection;  // unreachable: the window is at most that size
      selection.pairs[static_cast<std::size_t>(selection.count++)] = pair;
    }
  }
  return selection;
}

}  // namespace uno
