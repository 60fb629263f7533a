#include "nn/layer_requant.hpp"

#include "nn/kernels/reference/activation_lut.hpp"

namespace uno::nn {
namespace {

double scale_of(const Graph& graph, std::int32_t t) { return static_cast<double>(graph.tensor(t).quant.scale); }

// Accumulator (input scale * weight scale) -> the output scale.
void per_channel(const Layer& layer, const Graph& graph, std::span<QuantizedMultiplier> out) {
  const double in_scale = scale_of(graph, layer.inputs[0]);
  const double out_scale = scale_of(graph, layer.output);
  for (std::size_t c = 0; c < out.size(); ++c) {
    out[c] = quantize_multiplier(in_scale * static_cast<double>(layer.weights.scales[c]) / out_scale);
  }
}

// Accumulators of both weight sets -> Q.12 pre-activations.
void gru(const Layer& layer, const Graph& graph, std::span<QuantizedMultiplier> out) {
  const double x_scale = scale_of(graph, layer.inputs[0]);
  const double q12 = static_cast<double>(1 << kLutInputFracBits);
  const auto rows = static_cast<std::size_t>(kGruGates * layer.units);
  for (std::size_t r = 0; r < rows; ++r) {
    out[r] = quantize_multiplier(x_scale * static_cast<double>(layer.weights.scales[r]) * q12);
    out[rows + r] = quantize_multiplier(static_cast<double>(kGruStateScale) *
                                        static_cast<double>(layer.recurrent.scales[r]) * q12);
  }
}

}  // namespace

std::size_t multiplier_count(const Layer& layer, const Graph& graph) {
  switch (layer.kind) {
    case LayerKind::kConv2d:
    case LayerKind::kDepthwiseConv2d:
    case LayerKind::kLinear: return static_cast<std::size_t>(graph.tensor(layer.output).shape.c);
    case LayerKind::kGru: return static_cast<std::size_t>(2 * kGruGates * layer.units);
    case LayerKind::kConcatenation: return static_cast<std::size_t>(layer.input_count);
    case LayerKind::kCorrelation:
    case LayerKind::kGlobalAveragePool: return 1;
    case LayerKind::kMaxPool:
    case LayerKind::kAveragePool:
    case LayerKind::kUpsample2x:
    case LayerKind::kGridPool: return 0;
  }
  return 0;
}

void compute_multipliers(const Layer& layer, const Graph& graph, std::span<QuantizedMultiplier> out) {
  const double out_scale = scale_of(graph, layer.output);
  switch (layer.kind) {
    case LayerKind::kConv2d:
    case LayerKind::kDepthwiseConv2d:
    case LayerKind::kLinear: per_channel(layer, graph, out); return;
    case LayerKind::kGru: gru(layer, graph, out); return;
    case LayerKind::kConcatenation:
      for (std::size_t i = 0; i < out.size(); ++i)
        out[i] = quantize_multiplier(scale_of(graph, layer.inputs[i]) / out_scale);
      return;
    case LayerKind::kCorrelation: {
      const double channels = graph.tensor(layer.inputs[0]).shape.c;
      out[0] = quantize_multiplier(scale_of(graph, layer.inputs[0]) * scale_of(graph, layer.inputs[1]) /
                                   (channels * out_scale));
      return;
    }
    case LayerKind::kGlobalAveragePool: {
      const Shape& in = graph.tensor(layer.inputs[0]).shape;
      out[0] = quantize_multiplier(scale_of(graph, layer.inputs[0]) / (static_cast<double>(in.h) * in.w * out_scale));
      return;
    }
    case LayerKind::kMaxPool:
    case LayerKind::kAveragePool:
    case LayerKind::kUpsample2x:
    case LayerKind::kGridPool: return;
  }
}

}  // namespace uno::nn
