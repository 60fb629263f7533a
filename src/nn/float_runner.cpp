#include "nn/float_runner.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include "nn/kernels/kernels.hpp"

namespace uno::nn {

Status FloatRunner::configure(const Graph& graph) {
  graph_ = nullptr;
  if (!graph.status().ok()) return graph.status();
  values_.clear();
  for (const TensorDesc& t : graph.tensors()) values_.emplace_back(static_cast<std::size_t>(t.shape.elements()), 0.0f);
  graph_ = &graph;
  return ok_status();
}

void FloatRunner::invoke() {
  for (const Layer& layer : graph_->layers()) run_layer(layer);
}

void FloatRunner::run_layer(const Layer& layer) {
  const auto in_t = layer.inputs[0];
  const FloatIn in{values_[static_cast<std::size_t>(in_t)].data(), graph_->tensor(in_t).shape};
  const float in_scale = graph_->tensor(in_t).quant.scale;
  const FloatOut out{values_[static_cast<std::size_t>(layer.output)].data(), graph_->tensor(layer.output).shape};
  const auto input = [&](std::size_t k) {
    const std::int32_t t = layer.inputs[k];
    return FloatIn{values_[static_cast<std::size_t>(t)].data(), graph_->tensor(t).shape};
  };
  switch (layer.kind) {
    case LayerKind::kConv2d:
      return reference::conv2d_float(in, layer.weights, in_scale, layer.conv, layer.activation, out);
    case LayerKind::kDepthwiseConv2d:
      return reference::depthwise_conv2d_float(in, layer.weights, in_scale, layer.conv, layer.activation, out);
    case LayerKind::kLinear:
      return reference::fully_connected_float(in, layer.weights, in_scale, layer.activation, out);
    case LayerKind::kMaxPool: return reference::max_pool_float(in, layer.pool, out);
    case LayerKind::kAveragePool:
    case LayerKind::kGlobalAveragePool: return reference::average_pool_float(in, layer.pool, out);
    case LayerKind::kConcatenation: {
      std::array<FloatIn, kMaxLayerInputs> ins{};
      const std::size_t n = std::min(static_cast<std::size_t>(layer.input_count), ins.size());
      for (std::size_t k = 0; k < n; ++k) ins[k] = input(k);
      return reference::concatenation_float(std::span(ins.data(), n), out);
    }
    case LayerKind::kGru:
      return reference::gru_cell_float(in, input(1).data, GruWeights{layer.weights, layer.recurrent}, in_scale,
                                       layer.units, out.data);
    case LayerKind::kCorrelation: return reference::correlation_float(in, input(1), layer.max_displacement, out);
    case LayerKind::kUpsample2x: return reference::upsample2x_float(in, out);
    case LayerKind::kGridPool: return reference::grid_pool_float(in, out);
  }
}

void dequantize(std::span<const std::int8_t> q, const QuantParams& p, std::span<float> out) {
  for (std::size_t i = 0; i < q.size(); ++i) out[i] = p.scale * static_cast<float>(q[i] - p.zero_point);
}

void quantize(std::span<const float> v, const QuantParams& p, std::span<std::int8_t> out) {
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double q = std::round(static_cast<double>(v[i]) / p.scale) + p.zero_point;
    out[i] = static_cast<std::int8_t>(q < -128.0 ? -128 : (q > 127.0 ? 127 : q));
  }
}

}  // namespace uno::nn
