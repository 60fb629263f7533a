// GraphScorer: the sparse graph Phi on one pair: both frames' grid
// descriptors and the GRU state -> a keep logit; kept when it is > 0 (the
// Gumbel-Softmax's noise-free limit). keep_by_gumbel_vote() is the
// `--graph-samples N` variant: N seeded logistic (Gumbel difference)
// samples, kept when most of them keep; uno's portable Prng and det_log
// make it the same bits everywhere. Nothing here allocates after configure().
#pragma once

#include <cstdint>
#include <span>

#include "core/prng.hpp"
#include "nn/networks/network_runner.hpp"

namespace uno::nn {

class GraphScorer {
 public:
  Status configure(const NetworkValues& graph, const TensorDesc& descriptor);
  // The keep logit (real); NaN on a size mismatch.
  float keep_logit(std::span<const std::int8_t> descriptor_i, std::span<const std::int8_t> descriptor_j,
                   std::span<const std::int8_t> state);
  // The hard decision of the last keep_logit(): logit > 0, decided on the int8 value itself.
  bool kept() const;

 private:
  NetworkRunner runner_;
};

// Keep with logit l in the hard binary Gumbel-Softmax: keep iff l + g1 > g0,
// g0 - g1 ~ Logistic(0, 1) = log(U / (1 - U)). samples <= 1: the noise-free
// limit l > 0 (no draw); otherwise `samples` draws, kept if more than half keep.
bool keep_by_gumbel_vote(float keep_logit, std::int32_t samples, Prng& prng);

}  // namespace uno::nn
