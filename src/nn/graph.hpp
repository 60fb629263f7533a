// Graph: a model's layer list and tensor shapes, in execution order. Each
// add_* call checks its layer, derives the output shape and returns the new
// tensor's index; the first failure is kept (status()) and every later call
// returns -1, so a description can be written straight through and checked
// once. Weights are borrowed (see op_params.hpp). No heap: fixed tables.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "nn/capacities.hpp"
#include "nn/kernels/reference/gru.hpp"
#include "nn/kernels/reference/pooling.hpp"
#include "nn/op_params.hpp"
#include "nn/status.hpp"
#include "nn/tensor.hpp"

namespace uno::nn {

enum class LayerKind : std::uint8_t {
  kConv2d = 1,
  kDepthwiseConv2d = 2,
  kLinear = 3,
  kMaxPool = 4,
  kAveragePool = 5,
  kConcatenation = 6,
  kGru = 7,
  kCorrelation = 8,
  kGlobalAveragePool = 9,  // the mean of each channel over the whole map, requantised
  kUpsample2x = 10,        // nearest neighbour, twice the height and width
  kGridPool = 11,          // the mean over each of rows x cols cells (PyTorch's AdaptiveAvgPool2d)
};

struct TensorDesc {
  Shape shape;
  QuantParams quant;
};

struct Layer {
  LayerKind kind = LayerKind::kConv2d;
  std::array<std::int32_t, kMaxLayerInputs> inputs{};
  std::int32_t input_count = 0;
  std::int32_t output = -1;
  ConvGeometry conv;
  PoolGeometry pool;
  Activation activation = Activation::kNone;
  std::int32_t max_displacement = 0;  // correlation
  std::int32_t units = 0;             // GRU
  Weights weights;                    // GRU: the input weights
  Weights recurrent;                  // GRU only
};

class Graph {
 public:
  std::int32_t add_input(Shape shape, QuantParams quant);
  std::int32_t add_conv2d(std::int32_t input, std::int32_t out_channels, ConvGeometry g, Activation act,
                          const Weights& w, QuantParams out);
  std::int32_t add_depthwise_conv2d(std::int32_t input, ConvGeometry g, Activation act, const Weights& w,
                                    QuantParams out);
  std::int32_t add_linear(std::int32_t input, std::int32_t units, Activation act, const Weights& w, QuantParams out);
  std::int32_t add_max_pool(std::int32_t input, PoolGeometry g);
  std::int32_t add_average_pool(std::int32_t input, PoolGeometry g);
  // The mean of every channel, requantised to `out`.
  std::int32_t add_global_average_pool(std::int32_t input, QuantParams out);
  // Nearest-neighbour 2x upsampling and the rows x cols grid mean keep the
  // input's quantisation (they copy or average values).
  std::int32_t add_upsample2x(std::int32_t input);
  std::int32_t add_grid_pool(std::int32_t input, std::int32_t rows, std::int32_t cols);
  std::int32_t add_concatenation(std::span<const std::int32_t> inputs, QuantParams out);
  // h: a graph input of units values with kGruStateQuant; the output is h'.
  std::int32_t add_gru(std::int32_t x, std::int32_t h, std::int32_t units, const GruWeights& w);
  std::int32_t add_correlation(std::int32_t a, std::int32_t b, std::int32_t max_displacement, QuantParams out);
  void mark_output(std::int32_t tensor);

  const Status& status() const { return status_; }
  std::span<const TensorDesc> tensors() const { return {tensors_.data(), static_cast<std::size_t>(tensor_count_)}; }
  std::span<const Layer> layers() const { return {layers_.data(), static_cast<std::size_t>(layer_count_)}; }
  std::span<const std::int32_t> inputs() const { return {inputs_.data(), static_cast<std::size_t>(input_count_)}; }
  std::span<const std::int32_t> outputs() const { return {outputs_.data(), static_cast<std::size_t>(output_count_)}; }
  const TensorDesc& tensor(std::int32_t i) const { return tensors_[static_cast<std::size_t>(i)]; }

 private:
  bool check(bool condition, ErrorKind kind, const char* what, std::int32_t index);
  bool check_tensor(std::int32_t t);
  bool check_weights(const Weights& w);
  std::int32_t add_layer(Layer layer, Shape out_shape, QuantParams out_quant);
  std::int32_t add_pool(LayerKind kind, std::int32_t input, PoolGeometry g);
  std::int32_t add_filtered(LayerKind kind, std::int32_t input, Shape out_shape, ConvGeometry g, Activation act,
                            const Weights& w, QuantParams out);

  Status status_;
  std::array<TensorDesc, kMaxTensors> tensors_{};
  std::array<Layer, kMaxLayers> layers_{};
  std::array<std::int32_t, kMaxGraphInputs> inputs_{};
  std::array<std::int32_t, kMaxGraphOutputs> outputs_{};
  std::int32_t tensor_count_ = 0;
  std::int32_t layer_count_ = 0;
  std::int32_t input_count_ = 0;
  std::int32_t output_count_ = 0;
};

// Output extent of a sliding window: (in + 2 pad - kernel) / stride + 1.
std::int32_t window_output_extent(std::int32_t in, std::int32_t kernel, std::int32_t stride, std::int32_t pad);

}  // namespace uno::nn
