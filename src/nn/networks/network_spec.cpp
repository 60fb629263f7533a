#include "nn/networks/network_spec.hpp"

#include "nn/kernels/reference/gru.hpp"

namespace uno::nn {

Shape NetworkSpec::tensor_shape(std::int32_t t) const {
  if (t < input_count) return inputs[static_cast<std::size_t>(t)].shape;
  return layers[static_cast<std::size_t>(t - input_count)].output;
}

bool spec_layer_has_weights(LayerKind kind) {
  return kind == LayerKind::kConv2d || kind == LayerKind::kDepthwiseConv2d || kind == LayerKind::kLinear ||
         kind == LayerKind::kGru;
}

bool NetworkSpecBuilder::check(bool condition, ErrorKind kind, const char* what) {
  if (!spec_.status.ok()) return false;
  if (!condition) spec_.status = fail(kind, what, spec_.layer_count);
  return condition;
}

bool NetworkSpecBuilder::check_tensor(std::int32_t t) {
  return check(t >= 0 && t < spec_.tensor_count(), ErrorKind::kBadTensor, "layer input names no tensor");
}

std::int32_t NetworkSpecBuilder::input(const char* name, Shape shape) {
  if (!check(spec_.layer_count == 0 && spec_.input_count < kMaxGraphInputs, ErrorKind::kCapacity,
             "inputs come before layers, at most kMaxGraphInputs") ||
      !check(shape.valid(), ErrorKind::kBadShape, "input shape is empty")) {
    return -1;
  }
  spec_.inputs[static_cast<std::size_t>(spec_.input_count)] = {name, shape, false};
  return spec_.input_count++;
}

std::int32_t NetworkSpecBuilder::gru_state_input(const char* name, std::int32_t units) {
  const std::int32_t t = input(name, Shape{1, 1, units});
  if (t >= 0) spec_.inputs[static_cast<std::size_t>(t)].gru_state = true;
  return t;
}

std::int32_t NetworkSpecBuilder::add(SpecLayer layer, Shape out) {
  if (!check(spec_.layer_count < kMaxLayers, ErrorKind::kCapacity, "too many layers") ||
      !check(out.valid(), ErrorKind::kBadShape, "layer output shape is empty")) {
    return -1;
  }
  layer.output = out;
  layer.bias = spec_layer_has_weights(layer.kind);
  spec_.layers[static_cast<std::size_t>(spec_.layer_count++)] = layer;
  return spec_.tensor_count() - 1;
}

std::int32_t NetworkSpecBuilder::windowed(const char* name, LayerKind kind, std::int32_t x, std::int32_t out_c,
                                          std::int32_t kernel, std::int32_t stride, std::int32_t pad, Activation act) {
  if (!check_tensor(x) || !check(kernel >= 1 && stride >= 1 && pad >= 0 && pad < kernel, ErrorKind::kBadParams,
                                 "kernel, stride or padding")) {
    return -1;
  }
  const Shape in = spec_.tensor_shape(x);
  SpecLayer layer;
  layer.name = name;
  layer.kind = kind;
  layer.inputs[0] = x;
  layer.input_count = 1;
  layer.kernel = kernel;
  layer.stride = stride;
  layer.pad = pad;
  layer.activation = act;
  const Shape out{window_output_extent(in.h, kernel, stride, pad), window_output_extent(in.w, kernel, stride, pad),
                  out_c > 0 ? out_c : in.c};
  return add(layer, out);
}

std::int32_t NetworkSpecBuilder::conv2d(const char* name, std::int32_t x, std::int32_t out_channels, ConvGeometry g,
                                        Activation act) {
  if (!check(out_channels > 0, ErrorKind::kBadShape, "convolution without output channels")) return -1;
  return windowed(name, LayerKind::kConv2d, x, out_channels, g.kernel, g.stride, g.pad, act);
}

std::int32_t NetworkSpecBuilder::depthwise_conv2d(const char* name, std::int32_t x, ConvGeometry g, Activation act) {
  return windowed(name, LayerKind::kDepthwiseConv2d, x, 0, g.kernel, g.stride, g.pad, act);
}

std::int32_t NetworkSpecBuilder::linear(const char* name, std::int32_t x, std::int32_t units, Activation act) {
  if (!check_tensor(x) || !check(units > 0, ErrorKind::kBadShape, "linear layer without units")) return -1;
  SpecLayer layer;
  layer.name = name;
  layer.kind = LayerKind::kLinear;
  layer.inputs[0] = x;
  layer.input_count = 1;
  layer.activation = act;
  return add(layer, Shape{1, 1, units});
}

std::int32_t NetworkSpecBuilder::max_pool(const char* name, std::int32_t x, PoolGeometry g) {
  return windowed(name, LayerKind::kMaxPool, x, 0, g.kernel, g.stride, g.pad, Activation::kNone);
}

std::int32_t NetworkSpecBuilder::average_pool(const char* name, std::int32_t x, PoolGeometry g) {
  return windowed(name, LayerKind::kAveragePool, x, 0, g.kernel, g.stride, g.pad, Activation::kNone);
}

std::int32_t NetworkSpecBuilder::grid_pool(const char* name, std::int32_t x, std::int32_t rows, std::int32_t cols) {
  if (!check_tensor(x)) return -1;
  const Shape in = spec_.tensor_shape(x);
  if (!check(rows >= 1 && cols >= 1 && in.h >= rows && in.w >= cols, ErrorKind::kBadShape,
             "grid pool: the map is smaller than the grid")) {
    return -1;
  }
  SpecLayer layer;
  layer.name = name;
  layer.kind = LayerKind::kGridPool;
  layer.inputs[0] = x;
  layer.input_count = 1;
  return add(layer, Shape{rows, cols, in.c});
}

std::int32_t NetworkSpecBuilder::global_average_pool(const char* name, std::int32_t x) {
  if (!check_tensor(x)) return -1;
  const Shape in = spec_.tensor_shape(x);
  const std::int32_t k = in.h > in.w ? in.h : in.w;
  SpecLayer layer;
  layer.name = name;
  layer.kind = LayerKind::kGlobalAveragePool;
  layer.inputs[0] = x;
  layer.input_count = 1;
  layer.kernel = k;
  layer.stride = k;
  return add(layer, Shape{1, 1, in.c});
}

std::int32_t NetworkSpecBuilder::concatenation(const char* name, std::span<const std::int32_t> xs) {
  if (!check(!xs.empty() && xs.size() <= kMaxLayerInputs, ErrorKind::kCapacity, "concatenation of 1 to 4 tensors")) {
    return -1;
  }
  SpecLayer layer;
  layer.name = name;
  layer.kind = LayerKind::kConcatenation;
  Shape out{0, 0, 0};
  for (const std::int32_t t : xs) {
    if (!check_tensor(t)) return -1;
    const Shape s = spec_.tensor_shape(t);
    if (out.c == 0) out = Shape{s.h, s.w, 0};
    if (!check(s.h == out.h && s.w == out.w, ErrorKind::kBadShape, "concatenated maps differ in size")) return -1;
    out.c += s.c;
    layer.inputs[static_cast<std::size_t>(layer.input_count++)] = t;
  }
  return add(layer, out);
}

std::int32_t NetworkSpecBuilder::gru(const char* name, std::int32_t x, std::int32_t h) {
  if (!check_tensor(x) || !check_tensor(h) ||
      !check(h < spec_.input_count && spec_.inputs[static_cast<std::size_t>(h)].gru_state, ErrorKind::kBadTensor,
             "a GRU's state must be a gru_state_input")) {
    return -1;
  }
  SpecLayer layer;
  layer.name = name;
  layer.kind = LayerKind::kGru;
  layer.inputs = {x, h, 0, 0};
  layer.input_count = 2;
  return add(layer, spec_.tensor_shape(h));
}

std::int32_t NetworkSpecBuilder::correlation(const char* name, std::int32_t a, std::int32_t b,
                                             std::int32_t max_displacement) {
  if (!check_tensor(a) || !check_tensor(b) ||
      !check(spec_.tensor_shape(a) == spec_.tensor_shape(b), ErrorKind::kBadShape, "correlated maps differ") ||
      !check(max_displacement >= 0 && max_displacement <= kMaxDisplacement, ErrorKind::kBadParams,
             "correlation displacement out of range")) {
    return -1;
  }
  SpecLayer layer;
  layer.name = name;
  layer.kind = LayerKind::kCorrelation;
  layer.inputs = {a, b, 0, 0};
  layer.input_count = 2;
  layer.max_displacement = max_displacement;
  const Shape in = spec_.tensor_shape(a);
  const std::int32_t side = 2 * max_displacement + 1;
  return add(layer, Shape{in.h, in.w, side * side});
}

std::int32_t NetworkSpecBuilder::upsample2x(const char* name, std::int32_t x) {
  if (!check_tensor(x)) return -1;
  const Shape in = spec_.tensor_shape(x);
  SpecLayer layer;
  layer.name = name;
  layer.kind = LayerKind::kUpsample2x;
  layer.inputs[0] = x;
  layer.input_count = 1;
  return add(layer, Shape{2 * in.h, 2 * in.w, in.c});
}

void NetworkSpecBuilder::output(std::int32_t t) {
  if (!check_tensor(t) || !check(spec_.output_count < kMaxGraphOutputs, ErrorKind::kCapacity, "too many outputs")) {
    return;
  }
  spec_.outputs[static_cast<std::size_t>(spec_.output_count++)] = t;
}

}  // namespace uno::nn
