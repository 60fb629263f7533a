#include "nn/model_format.hpp"

namespace uno::nn {

int weight_block_count(LayerKind kind) {
  switch (kind) {
    case LayerKind::kConv2d:
    case LayerKind::kDepthwiseConv2d:
    case LayerKind::kLinear: return 1;
    case LayerKind::kGru: return 2;
    case LayerKind::kMaxPool:
    case LayerKind::kAveragePool:
    case LayerKind::kGlobalAveragePool:
    case LayerKind::kConcatenation:
    case LayerKind::kCorrelation:
    case LayerKind::kUpsample2x:
    case LayerKind::kGridPool: return 0;
  }
  return 0;
}

WeightBlockSize expected_block_size(const Layer& layer, const Graph& graph, int block) {
  const Shape& in = graph.tensor(layer.inputs[0]).shape;
  const Shape& out = graph.tensor(layer.output).shape;
  const std::int64_t k2 = static_cast<std::int64_t>(layer.conv.kernel) * layer.conv.kernel;
  switch (layer.kind) {
    case LayerKind::kConv2d: return {out.c * k2 * in.c, out.c};
    case LayerKind::kDepthwiseConv2d: return {k2 * in.c, in.c};
    case LayerKind::kLinear: return {out.c * in.elements(), out.c};
    case LayerKind::kGru: {
      const std::int64_t rows = static_cast<std::int64_t>(kGruGates) * layer.units;
      return {rows * (block == 0 ? in.elements() : layer.units), rows};
    }
    default: return {};
  }
}

bool known_layer_kind(std::uint8_t kind) { return kind >= 1 && kind <= 11; }

}  // namespace uno::nn
