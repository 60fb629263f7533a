#include "nn/graph_macs.hpp"

namespace uno::nn {

std::int64_t layer_macs(const Layer& layer, const Graph& graph) {
  const Shape& in = graph.tensor(layer.inputs[0]).shape;
  const Shape& out = graph.tensor(layer.output).shape;
  const std::int64_t k2 = static_cast<std::int64_t>(layer.conv.kernel) * layer.conv.kernel;
  switch (layer.kind) {
    case LayerKind::kConv2d: return out.elements() * k2 * in.c;
    case LayerKind::kDepthwiseConv2d: return out.elements() * k2;
    case LayerKind::kLinear: return out.elements() * in.elements();
    case LayerKind::kGru: return static_cast<std::int64_t>(kGruGates) * layer.units * (in.elements() + layer.units);
    case LayerKind::kCorrelation: return out.elements() * in.c;
    case LayerKind::kMaxPool:
    case LayerKind::kAveragePool:
    case LayerKind::kGlobalAveragePool:
    case LayerKind::kUpsample2x:
    case LayerKind::kGridPool:
    case LayerKind::kConcatenation: return 0;
  }
  return 0;
}

std::int64_t graph_macs(const Graph& graph) {
  std::int64_t total = 0;
  for (const Layer& layer : graph.layers()) total += layer_macs(layer, graph);
  return total;
}

}  // namespace uno::nn
