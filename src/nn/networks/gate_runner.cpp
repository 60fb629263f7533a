#include "nn/networks/gate_runner.hpp"

#include <algorithm>

#include "nn/float_runner.hpp"

namespace uno::nn {

std::array<float, networks::kGeometricFeatures> encode_geometric(const GeometricConfidence& c) {
  return {static_cast<float>(c.inlier_count) / 100.0f, static_cast<float>(c.inlier_ratio),
          static_cast<float>(c.parallax_px / 10.0), c.essential ? 1.0f : 0.0f};
}

std::int32_t hard_argmax(std::span<const std::int8_t> logits) {
  std::int32_t best = 0;
  for (std::size_t i = 1; i < logits.size(); ++i) {
    if (logits[i] > logits[static_cast<std::size_t>(best)]) best = static_cast<std::int32_t>(i);
  }
  return best;
}

Status GateRunner::configure(const NetworkValues& gate, std::int32_t learned_experts, const TensorDesc& volume) {
  if (!(gate.inputs[networks::kGateVolumeInput] == volume.quant)) {
    return fail(ErrorKind::kBadQuant, "gate volume input is not at the correlation volume's quantisation");
  }
  return runner_.configure(networks::gate_spec(learned_experts, volume.shape.h, volume.shape.w), gate);
}

std::int32_t GateRunner::choose(std::span<const std::int8_t> volume, std::span<const std::int8_t> state,
                                const GeometricConfidence& geometric) {
  if (!runner_.configured() || volume.size() != runner_.input(networks::kGateVolumeInput).size() ||
      state.size() != runner_.input(networks::kGateStateInput).size()) {
    return -1;
  }
  std::ranges::copy(volume, runner_.input(networks::kGateVolumeInput).begin());
  std::ranges::copy(state, runner_.input(networks::kGateStateInput).begin());
  const auto g = encode_geometric(geometric);
  quantize(g, runner_.input_desc(networks::kGateGeometricInput).quant, runner_.input(networks::kGateGeometricInput));
  if (!runner_.invoke().ok()) return -1;
  // The scale is positive: the int8 order is the logits' order.
  return hard_argmax(runner_.output(0));
}

}  // namespace uno::nn
