#include "nn/op_dispatch.hpp"

#include <algorithm>
#include <array>

#include "nn/kernels/kernels.hpp"

namespace uno::nn {
namespace {

Int8In in_view(const LayerRun& run, std::int32_t t) {
  const TensorDesc& d = run.graph->tensor(t);
  return {run.data[static_cast<std::size_t>(t)], d.shape, d.quant.zero_point};
}

Int8Out out_view(const LayerRun& run, std::int32_t t) {
  return {run.data[static_cast<std::size_t>(t)], run.graph->tensor(t).shape};
}

ChannelRequant channel_requant(const Layer& layer, const LayerRun& run) {
  return {run.multipliers, run.graph->tensor(layer.output).quant.zero_point, run.range};
}

void run_concatenation(const Layer& layer, const LayerRun& run) {
  std::array<reference::ConcatInput, kMaxLayerInputs> inputs{};
  const QuantParams& out_quant = run.graph->tensor(layer.output).quant;
  const std::size_t n = std::min(static_cast<std::size_t>(layer.input_count), inputs.size());
  for (std::size_t i = 0; i < n; ++i) {
    const std::int32_t t = layer.inputs[i];
    inputs[i] = {in_view(run, t), run.multipliers[i], run.graph->tensor(t).quant == out_quant};
  }
  kernels::concatenation(std::span(inputs.data(), n), out_quant.zero_point, out_view(run, layer.output));
}

void run_gru(const Layer& layer, const LayerRun& run) {
  const auto rows = static_cast<std::size_t>(kGruGates * layer.units);
  const reference::GruRequant rq{run.multipliers, run.multipliers + rows};
  kernels::gru_cell(in_view(run, layer.inputs[0]), run.data[static_cast<std::size_t>(layer.inputs[1])],
                    GruWeights{layer.weights, layer.recurrent}, rq, layer.units,
                    run.data[static_cast<std::size_t>(layer.output)]);
}

}  // namespace

void run_int8_layer(const Layer& layer, const LayerRun& run) {
  const Int8In in = in_view(run, layer.inputs[0]);
  const Int8Out out = out_view(run, layer.output);
  switch (layer.kind) {
    case LayerKind::kConv2d:
      kernels::conv2d(in, layer.weights.data, layer.weights.bias, layer.conv, channel_requant(layer, run), out);
      return;
    case LayerKind::kDepthwiseConv2d:
      kernels::depthwise_conv2d(in, layer.weights.data, layer.weights.bias, layer.conv, channel_requant(layer, run),
                                out);
      return;
    case LayerKind::kLinear:
      kernels::fully_connected(in, layer.weights.data, layer.weights.bias, channel_requant(layer, run), out);
      return;
    case LayerKind::kMaxPool: kernels::max_pool(in, layer.pool, out); return;
    case LayerKind::kAveragePool: kernels::average_pool(in, layer.pool, out); return;
    case LayerKind::kGlobalAveragePool:
      kernels::global_average_pool(in, run.multipliers[0], run.graph->tensor(layer.output).quant.zero_point, out);
      return;
    case LayerKind::kConcatenation: run_concatenation(layer, run); return;
    case LayerKind::kGru: run_gru(layer, run); return;
    case LayerKind::kCorrelation:
      kernels::correlation(in, in_view(run, layer.inputs[1]), layer.max_displacement, run.multipliers[0],
                           run.graph->tensor(layer.output).quant.zero_point, out);
      return;
    case LayerKind::kUpsample2x: kernels::upsample2x(in, out); return;
    case LayerKind::kGridPool: kernels::grid_pool(in, out); return;
  }
}

}  // namespace uno::nn
