#include "nn/networks/build_graph.hpp"

#include <algorithm>
#include <span>

#include "nn/kernels/reference/gru.hpp"

namespace uno::nn {
namespace {

std::int32_t add_spec_layer(const SpecLayer& l, const LayerValues& v, Graph& g) {
  const std::int32_t x = l.inputs[0];
  const ConvGeometry conv{l.kernel, l.stride, l.pad};
  const PoolGeometry pool{l.kernel, l.stride, l.pad};
  switch (l.kind) {
    case LayerKind::kConv2d: return g.add_conv2d(x, l.output.c, conv, l.activation, v.weights, v.output);
    case LayerKind::kDepthwiseConv2d: return g.add_depthwise_conv2d(x, conv, l.activation, v.weights, v.output);
    case LayerKind::kLinear: return g.add_linear(x, l.output.c, l.activation, v.weights, v.output);
    case LayerKind::kMaxPool: return g.add_max_pool(x, pool);
    case LayerKind::kAveragePool: return g.add_average_pool(x, pool);
    case LayerKind::kGlobalAveragePool: return g.add_global_average_pool(x, v.output);
    case LayerKind::kConcatenation:
      return g.add_concatenation(std::span(l.inputs.data(), static_cast<std::size_t>(l.input_count)), v.output);
    case LayerKind::kGru: return g.add_gru(x, l.inputs[1], l.output.c, GruWeights{v.weights, v.recurrent});
    case LayerKind::kCorrelation: return g.add_correlation(x, l.inputs[1], l.max_displacement, v.output);
    case LayerKind::kUpsample2x: return g.add_upsample2x(x);
    case LayerKind::kGridPool: return g.add_grid_pool(x, l.output.h, l.output.w);
  }
  return -1;
}

bool same_geometry(const SpecLayer& s, const Layer& l) {
  switch (s.kind) {
    case LayerKind::kConv2d:
    case LayerKind::kDepthwiseConv2d:
      return l.conv.kernel == s.kernel && l.conv.stride == s.stride && l.conv.pad == s.pad;
    case LayerKind::kMaxPool:
    case LayerKind::kAveragePool: return l.pool.kernel == s.kernel && l.pool.stride == s.stride && l.pool.pad == s.pad;
    case LayerKind::kCorrelation: return l.max_displacement == s.max_displacement;
    default: return true;
  }
}

SpecMismatch mismatch(const char* what, std::int32_t index, const char* layer) {
  return {fail(ErrorKind::kBadShape, what, index), layer};
}

SpecMismatch check_inputs(const NetworkSpec& spec, const Graph& graph) {
  if (graph.inputs().size() != static_cast<std::size_t>(spec.input_count)) {
    return mismatch("number of inputs differs from the network definition", -1, "");
  }
  for (std::int32_t i = 0; i < spec.input_count; ++i) {
    const SpecInput& s = spec.inputs[static_cast<std::size_t>(i)];
    const TensorDesc& t = graph.tensor(graph.inputs()[static_cast<std::size_t>(i)]);
    if (graph.inputs()[static_cast<std::size_t>(i)] != i || !(t.shape == s.shape)) {
      return mismatch("input shape differs from the network definition", i, s.name);
    }
    if (s.gru_state && !(t.quant == kGruStateQuant)) {
      return mismatch("GRU state input is not at scale 1/128, zero point 0", i, s.name);
    }
  }
  return {};
}

SpecMismatch check_layer(const SpecLayer& s, const Layer& l, const Graph& graph, std::int32_t i) {
  if (l.kind != s.kind) return mismatch("layer kind differs from the network definition", i, s.name);
  if (l.input_count != s.input_count) return mismatch("layer input count differs", i, s.name);
  for (std::int32_t k = 0; k < s.input_count; ++k) {
    if (l.inputs[static_cast<std::size_t>(k)] != s.inputs[static_cast<std::size_t>(k)]) {
      return mismatch("layer reads other tensors than the network definition", i, s.name);
    }
  }
  if (!same_geometry(s, l)) return mismatch("kernel, stride, padding or displacement differs", i, s.name);
  if (l.activation != s.activation) return mismatch("activation differs", i, s.name);
  if (!(graph.tensor(l.output).shape == s.output)) return mismatch("output shape differs", i, s.name);
  if (spec_layer_has_weights(s.kind) && (l.weights.bias != nullptr) != s.bias) {
    return mismatch("bias present where the definition has none, or missing", i, s.name);
  }
  return {};
}

}  // namespace

Status build_graph(const NetworkSpec& spec, const NetworkValues& values, Graph& graph) {
  graph = Graph{};
  UNO_NN_TRY(spec.status);
  for (std::int32_t i = 0; i < spec.input_count; ++i) {
    const SpecInput& in = spec.inputs[static_cast<std::size_t>(i)];
    (void)graph.add_input(in.shape, in.gru_state ? kGruStateQuant : values.inputs[static_cast<std::size_t>(i)]);
  }
  for (std::int32_t i = 0; i < spec.layer_count; ++i) {
    (void)add_spec_layer(spec.layers[static_cast<std::size_t>(i)], values.layers[static_cast<std::size_t>(i)], graph);
  }
  for (const std::int32_t t : spec.output_list()) graph.mark_output(t);
  return graph.status();
}

SpecMismatch check_graph(const NetworkSpec& spec, const Graph& graph) {
  if (!spec.status.ok()) return {spec.status, ""};
  SpecMismatch m = check_inputs(spec, graph);
  if (!m.status.ok()) return m;
  if (graph.layers().size() != static_cast<std::size_t>(spec.layer_count)) {
    return mismatch("number of layers differs from the network definition", -1, "");
  }
  for (std::int32_t i = 0; i < spec.layer_count; ++i) {
    m = check_layer(spec.layers[static_cast<std::size_t>(i)], graph.layers()[static_cast<std::size_t>(i)], graph, i);
    if (!m.status.ok()) return m;
  }
  const auto outs = graph.outputs();
  if (outs.size() != static_cast<std::size_t>(spec.output_count) ||
      !std::equal(outs.begin(), outs.end(), spec.outputs.begin())) {
    return mismatch("output list differs from the network definition", -1, "");
  }
  return {};
}

NetworkValues values_of(const Graph& graph) {
  NetworkValues v;
  for (std::size_t i = 0; i < graph.inputs().size(); ++i) v.inputs[i] = graph.tensor(graph.inputs()[i]).quant;
  for (std::size_t i = 0; i < graph.layers().size(); ++i) {
    const Layer& l = graph.layers()[i];
    v.layers[i] = {l.weights, l.recurrent, graph.tensor(l.output).quant};
  }
  return v;
}

}  // namespace uno::nn
