#include "nn/graph.hpp"

#include <algorithm>
#include <cstdint>

namespace uno::nn {

std::int32_t window_output_extent(std::int32_t in, std::int32_t kernel, std::int32_t stride, std::int32_t pad) {
  // In 64 bits: a model file's sizes are outside input, and in + 2 * pad
  // overflowed int32 for a fuzzed one (tests/fuzz/fuzz_model, UB). An extent
  // beyond int32 is then refused by the shape checks as any too-large one.
  const std::int64_t span = std::int64_t{in} + 2 * std::int64_t{pad} - kernel;
  if (span < 0) return 0;
  return static_cast<std::int32_t>(std::min<std::int64_t>(span / stride + 1, INT32_MAX));
}

bool Graph::check(bool condition, ErrorKind kind, const char* what, std::int32_t index) {
  if (!status_.ok()) return false;
  if (!condition) status_ = fail(kind, what, index);
  return condition;
}

bool Graph::check_tensor(std::int32_t t) {
  return check(t >= 0 && t < tensor_count_, ErrorKind::kBadTensor, "layer input names no tensor", layer_count_);
}

bool Graph::check_weights(const Weights& w) {
  return check(w.data != nullptr && w.scales != nullptr, ErrorKind::kMissingWeights, "layer has no weights or scales",
               layer_count_);
}

std::int32_t Graph::add_input(Shape shape, QuantParams quant) {
  if (!check(input_count_ < kMaxGraphInputs && tensor_count_ < kMaxTensors, ErrorKind::kCapacity,
             "too many graph inputs", input_count_) ||
      !check(shape.valid(), ErrorKind::kBadShape, "graph input shape is empty", tensor_count_) ||
      !check(valid_quant(quant), ErrorKind::kBadQuant, "graph input quantisation", tensor_count_)) {
    return -1;
  }
  tensors_[static_cast<std::size_t>(tensor_count_)] = {shape, quant};
  inputs_[static_cast<std::size_t>(input_count_++)] = tensor_count_;
  return tensor_count_++;
}

std::int32_t Graph::add_layer(Layer layer, Shape out_shape, QuantParams out_quant) {
  if (!check(layer_count_ < kMaxLayers && tensor_count_ < kMaxTensors, ErrorKind::kCapacity, "too many layers",
             layer_count_) ||
      !check(out_shape.valid(), ErrorKind::kBadShape, "layer output shape is empty", layer_count_) ||
      !check(valid_quant(out_quant), ErrorKind::kBadQuant, "layer output quantisation", layer_count_)) {
    return -1;
  }
  layer.output = tensor_count_;
  tensors_[static_cast<std::size_t>(tensor_count_)] = {out_shape, out_quant};
  layers_[static_cast<std::size_t>(layer_count_++)] = layer;
  return tensor_count_++;
}

std::int32_t Graph::add_filtered(LayerKind kind, std::int32_t input, Shape out_shape, ConvGeometry g, Activation act,
                                 const Weights& w, QuantParams out) {
  Layer layer;
  layer.kind = kind;
  layer.inputs[0] = input;
  layer.input_count = 1;
  layer.conv = g;
  layer.activation = act;
  layer.weights = w;
  return add_layer(layer, out_shape, out);
}

std::int32_t Graph::add_conv2d(std::int32_t input, std::int32_t out_channels, ConvGeometry g, Activation act,
                               const Weights& w, QuantParams out) {
  if (!check_tensor(input) || !check_weights(w) ||
      !check(g.kernel >= 1 && g.kernel <= kMaxKernel && g.stride >= 1 && g.pad >= 0 && g.pad < g.kernel,
             ErrorKind::kBadParams, "convolution kernel, stride or padding", layer_count_)) {
    return -1;
  }
  const Shape& in = tensor(input).shape;
  const Shape shape{window_output_extent(in.h, g.kernel, g.stride, g.pad),
                    window_output_extent(in.w, g.kernel, g.stride, g.pad), out_channels};
  return add_filtered(LayerKind::kConv2d, input, shape, g, act, w, out);
}

std::int32_t Graph::add_depthwise_conv2d(std::int32_t input, ConvGeometry g, Activation act, const Weights& w,
                                         QuantParams out) {
  if (!check_tensor(input) || !check_weights(w) ||
      !check(g.kernel >= 1 && g.kernel <= kMaxKernel && g.stride >= 1 && g.pad >= 0 && g.pad < g.kernel,
             ErrorKind::kBadParams, "depthwise kernel, stride or padding", layer_count_)) {
    return -1;
  }
  const Shape& in = tensor(input).shape;
  const Shape shape{window_output_extent(in.h, g.kernel, g.stride, g.pad),
                    window_output_extent(in.w, g.kernel, g.stride, g.pad), in.c};
  return add_filtered(LayerKind::kDepthwiseConv2d, input, shape, g, act, w, out);
}

std::int32_t Graph::add_linear(std::int32_t input, std::int32_t units, Activation act, const Weights& w,
                               QuantParams out) {
  if (!check_tensor(input) || !check_weights(w)) return -1;
  return add_filtered(LayerKind::kLinear, input, Shape{1, 1, units}, ConvGeometry{}, act, w, out);
}

std::int32_t Graph::add_pool(LayerKind kind, std::int32_t input, PoolGeometry g) {
  if (!check_tensor(input) || !check(g.kernel >= 1 && g.stride >= 1 && g.pad >= 0 && g.pad < g.kernel,
                                     ErrorKind::kBadParams, "pooling kernel, stride or padding", layer_count_)) {
    return -1;
  }
  const TensorDesc in = tensor(input);
  Layer layer;
  layer.kind = kind;
  layer.inputs[0] = input;
  layer.input_count = 1;
  layer.pool = g;
  const Shape shape{window_output_extent(in.shape.h, g.kernel, g.stride, g.pad),
                    window_output_extent(in.shape.w, g.kernel, g.stride, g.pad), in.shape.c};
  return add_layer(layer, shape, in.quant);
}

std::int32_t Graph::add_max_pool(std::int32_t input, PoolGeometry g) { return add_pool(LayerKind::kMaxPool, input, g); }

std::int32_t Graph::add_average_pool(std::int32_t input, PoolGeometry g) {
  return add_pool(LayerKind::kAveragePool, input, g);
}

std::int32_t Graph::add_global_average_pool(std::int32_t input, QuantParams out) {
  if (!check_tensor(input)) return -1;
  const Shape in = tensor(input).shape;
  if (!check(static_cast<std::int64_t>(in.h) * in.w <= kMaxGlobalPoolPixels, ErrorKind::kBadShape,
             "global average over more than kMaxGlobalPoolPixels", layer_count_)) {
    return -1;
  }
  // One window of the larger side: the float reference clips it to the whole map.
  const std::int32_t k = in.h > in.w ? in.h : in.w;
  Layer layer;
  layer.kind = LayerKind::kGlobalAveragePool;
  layer.inputs[0] = input;
  layer.input_count = 1;
  layer.pool = PoolGeometry{k, k, 0};
  return add_layer(layer, Shape{1, 1, in.c}, out);
}

std::int32_t Graph::add_upsample2x(std::int32_t input) {
  if (!check_tensor(input)) return -1;
  const TensorDesc in = tensor(input);
  Layer layer;
  layer.kind = LayerKind::kUpsample2x;
  layer.inputs[0] = input;
  layer.input_count = 1;
  return add_layer(layer, Shape{2 * in.shape.h, 2 * in.shape.w, in.shape.c}, in.quant);
}

std::int32_t Graph::add_grid_pool(std::int32_t input, std::int32_t rows, std::int32_t cols) {
  if (!check_tensor(input)) return -1;
  const TensorDesc in = tensor(input);
  if (!check(rows >= 1 && cols >= 1 && rows <= in.shape.h && cols <= in.shape.w, ErrorKind::kBadShape,
             "grid pool: the map is smaller than the grid", layer_count_)) {
    return -1;
  }
  Layer layer;
  layer.kind = LayerKind::kGridPool;
  layer.inputs[0] = input;
  layer.input_count = 1;
  return add_layer(layer, Shape{rows, cols, in.shape.c}, in.quant);
}

std::int32_t Graph::add_concatenation(std::span<const std::int32_t> inputs, QuantParams out) {
  if (!check(!inputs.empty() && inputs.size() <= kMaxLayerInputs, ErrorKind::kCapacity,
             "concatenation takes 1 to kMaxLayerInputs inputs", layer_count_)) {
    return -1;
  }
  Layer layer;
  layer.kind = LayerKind::kConcatenation;
  Shape shape{0, 0, 0};
  for (const std::int32_t t : inputs) {
    if (!check_tensor(t)) return -1;
    const Shape& s = tensor(t).shape;
    if (shape.c == 0) shape = Shape{s.h, s.w, 0};
    if (!check(s.h == shape.h && s.w == shape.w, ErrorKind::kBadShape, "concatenated maps differ in size",
               layer_count_)) {
      return -1;
    }
    shape.c += s.c;
    layer.inputs[static_cast<std::size_t>(layer.input_count++)] = t;
  }
  return add_layer(layer, shape, out);
}

std::int32_t Graph::add_gru(std::int32_t x, std::int32_t h, std::int32_t units, const GruWeights& w) {
  if (!check_tensor(x) || !check_tensor(h) || !check_weights(w.input) || !check_weights(w.recurrent) ||
      !check(tensor(h).shape.elements() == units && tensor(h).quant == kGruStateQuant, ErrorKind::kBadShape,
             "GRU state must hold `units` values at scale 1/128, zero point 0", layer_count_)) {
    return -1;
  }
  Layer layer;
  layer.kind = LayerKind::kGru;
  layer.inputs = {x, h, 0, 0};
  layer.input_count = 2;
  layer.units = units;
  layer.weights = w.input;
  layer.recurrent = w.recurrent;
  return add_layer(layer, Shape{1, 1, units}, kGruStateQuant);
}

std::int32_t Graph::add_correlation(std::int32_t a, std::int32_t b, std::int32_t max_displacement, QuantParams out) {
  if (!check_tensor(a) || !check_tensor(b) ||
      !check(tensor(a).shape == tensor(b).shape, ErrorKind::kBadShape, "correlated maps differ in shape",
             layer_count_) ||
      !check(max_displacement >= 0 && max_displacement <= kMaxDisplacement, ErrorKind::kBadParams,
             "correlation displacement out of range", layer_count_)) {
    return -1;
  }
  Layer layer;
  layer.kind = LayerKind::kCorrelation;
  layer.inputs = {a, b, 0, 0};
  layer.input_count = 2;
  layer.max_displacement = max_displacement;
  const std::int32_t side = 2 * max_displacement + 1;
  return add_layer(layer, Shape{tensor(a).shape.h, tensor(a).shape.w, side * side}, out);
}

void Graph::mark_output(std::int32_t t) {
  if (!check_tensor(t) || !check(output_count_ < kMaxGraphOutputs, ErrorKind::kCapacity, "too many graph outputs", t)) {
    return;
  }
  outputs_[static_cast<std::size_t>(output_count_++)] = t;
}

}  // namespace uno::nn
