// NetworkSpec: the architecture of one network, written once and read by
// both sides: the runtime builds an nn::Graph from it (build_graph.hpp) and
// checks model files against it; the training tool walks the same layer
// list to create its parameters and its differentiable forward pass. It
// holds layer kinds, channels, geometry, activations and wiring only: no
// weights, no quantisation, no I/O, no heap (fixed tables, names are string
// literals).
//
// Tensors are numbered as in the engine and the model file: the inputs
// first (0 .. input_count - 1), then layer i's output is tensor
// input_count + i. A layer's `inputs` are such indices.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "nn/capacities.hpp"
#include "nn/graph.hpp"
#include "nn/op_params.hpp"
#include "nn/status.hpp"
#include "nn/tensor.hpp"

namespace uno::nn {

// One input of a network. A GRU state input (gru_state) always has the
// engine's fixed state quantisation kGruStateQuant; every other input's
// quantisation comes from the model file.
struct SpecInput {
  const char* name = "";
  Shape shape;
  bool gru_state = false;
};

struct SpecLayer {
  const char* name = "";  // unique in its network: error messages, the trainer's parameter names
  LayerKind kind = LayerKind::kConv2d;
  std::array<std::int32_t, kMaxLayerInputs> inputs{};  // tensor indices (GRU: x, h; correlation: a, b)
  std::int32_t input_count = 0;
  std::int32_t kernel = 1;  // conv, depthwise, pools (square)
  std::int32_t stride = 1;
  std::int32_t pad = 0;
  std::int32_t max_displacement = 0;  // correlation
  Activation activation = Activation::kNone;
  bool bias = false;  // weighted layers: whether the weight blocks carry a bias
  Shape output;       // derived by NetworkSpecBuilder; conv/linear channels and GRU units are output.c
};

struct NetworkSpec {
  const char* name = "";
  std::array<SpecInput, kMaxGraphInputs> inputs{};
  std::array<SpecLayer, kMaxLayers> layers{};
  std::array<std::int32_t, kMaxGraphOutputs> outputs{};
  std::int32_t input_count = 0;
  std::int32_t layer_count = 0;
  std::int32_t output_count = 0;
  Status status;  // the first error the builder met (a network definition bug), or ok

  std::int32_t tensor_count() const { return input_count + layer_count; }
  Shape tensor_shape(std::int32_t t) const;
  std::span<const SpecLayer> layer_list() const { return {layers.data(), static_cast<std::size_t>(layer_count)}; }
  std::span<const SpecInput> input_list() const { return {inputs.data(), static_cast<std::size_t>(input_count)}; }
  std::span<const std::int32_t> output_list() const { return {outputs.data(), static_cast<std::size_t>(output_count)}; }
};

// Whether a layer kind carries weights, and how many blocks (GRU: input
// then recurrent), as in the model file.
bool spec_layer_has_weights(LayerKind kind);

// Writes a NetworkSpec straight through, deriving every output shape with
// the engine's own rules; every call returns the new tensor's index (-1
// after the first error, which spec().status keeps). Weighted layers get a
// bias.
class NetworkSpecBuilder {
 public:
  explicit NetworkSpecBuilder(const char* network_name) { spec_.name = network_name; }

  std::int32_t input(const char* name, Shape shape);
  std::int32_t gru_state_input(const char* name, std::int32_t units);
  std::int32_t conv2d(const char* name, std::int32_t x, std::int32_t out_channels, ConvGeometry g, Activation act);
  std::int32_t depthwise_conv2d(const char* name, std::int32_t x, ConvGeometry g, Activation act);
  std::int32_t linear(const char* name, std::int32_t x, std::int32_t units, Activation act);
  std::int32_t max_pool(const char* name, std::int32_t x, PoolGeometry g);
  std::int32_t average_pool(const char* name, std::int32_t x, PoolGeometry g);
  // The mean over each of rows x cols cells tiling the map, whatever the
  // map's size (>= the grid; PyTorch's AdaptiveAvgPool2d): layers after it
  // see the same shape for every input aspect, so one set of weights serves
  // every camera.
  std::int32_t grid_pool(const char* name, std::int32_t x, std::int32_t rows, std::int32_t cols);
  std::int32_t global_average_pool(const char* name, std::int32_t x);
  std::int32_t concatenation(const char* name, std::span<const std::int32_t> xs);
  std::int32_t gru(const char* name, std::int32_t x, std::int32_t h);
  std::int32_t correlation(const char* name, std::int32_t a, std::int32_t b, std::int32_t max_displacement);
  std::int32_t upsample2x(const char* name, std::int32_t x);
  void output(std::int32_t t);

  const NetworkSpec& spec() const { return spec_; }

 private:
  bool check(bool condition, ErrorKind kind, const char* what);
  bool check_tensor(std::int32_t t);
  std::int32_t add(SpecLayer layer, Shape out);
  std::int32_t windowed(const char* name, LayerKind kind, std::int32_t x, std::int32_t out_c, std::int32_t kernel,
                        std::int32_t stride, std::int32_t pad, Activation act);

  NetworkSpec spec_;
};

}  // namespace uno::nn
