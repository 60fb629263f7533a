#include "nn/networks/graph_runner.hpp"

#include <algorithm>
#include <limits>

#include "core/det_math.hpp"
#include "nn/networks/graph_scorer.hpp"

namespace uno::nn {

Status GraphScorer::configure(const NetworkValues& graph, const TensorDesc& descriptor) {
  if (!(graph.inputs[0] == descriptor.quant) || !(graph.inputs[1] == descriptor.quant)) {
    return fail(ErrorKind::kBadQuant, "graph scorer inputs are not at the encoder descriptor's quantisation");
  }
  return runner_.configure(networks::graph_scorer_spec(), graph);
}

float GraphScorer::keep_logit(std::span<const std::int8_t> descriptor_i, std::span<const std::int8_t> descriptor_j,
                              std::span<const std::int8_t> state) {
  if (!runner_.configured() || descriptor_i.size() != runner_.input(0).size() ||
      descriptor_j.size() != runner_.input(1).size() || state.size() != runner_.input(2).size()) {
    return std::numeric_limits<float>::quiet_NaN();
  }
  std::ranges::copy(descriptor_i, runner_.input(0).begin());
  std::ranges::copy(descriptor_j, runner_.input(1).begin());
  std::ranges::copy(state, runner_.input(2).begin());
  if (!runner_.invoke().ok()) return std::numeric_limits<float>::quiet_NaN();
  return dequantize_value(runner_.output(0)[0], runner_.output_desc(0).quant);
}

bool GraphScorer::kept() const { return runner_.output(0)[0] > runner_.output_desc(0).quant.zero_point; }

bool keep_by_gumbel_vote(float keep_logit, std::int32_t samples, Prng& prng) {
  if (samples <= 1) return keep_logit > 0.0f;
  std::int32_t keeps = 0;
  for (std::int32_t s = 0; s < samples; ++s) {
    const double u = 1.0 - prng.uniform01();  // (0, 1]
    // u = 1 gives log(1 / 0): +infinity noise, a keep; still deterministic.
    const double noise = u >= 1.0 ? std::numeric_limits<double>::infinity() : det_log(u / (1.0 - u));
    if (static_cast<double>(keep_logit) + noise > 0.0) ++keeps;
  }
  return 2 * keeps > samples;
}

}  // namespace uno::nn
