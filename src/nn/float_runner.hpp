// FloatRunner: the float reference of a whole Graph, for tests and for
// measuring quantisation error. Weights are the int8 ones dequantised,
// activations are float, nothing is requantised. It allocates (one vector
// per tensor, at configure time) and is not meant for the device.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "nn/graph.hpp"
#include "nn/status.hpp"

namespace uno::nn {

class FloatRunner {
 public:
  Status configure(const Graph& graph);
  void invoke();
  std::span<float> tensor(std::int32_t t) { return values_[static_cast<std::size_t>(t)]; }

 private:
  void run_layer(const Layer& layer);

  const Graph* graph_ = nullptr;
  std::vector<std::vector<float>> values_;
};

// real = scale * (q - zero_point), and its inverse rounded and saturated.
void dequantize(std::span<const std::int8_t> q, const QuantParams& p, std::span<float> out);
void quantize(std::span<const float> v, const QuantParams& p, std::span<std::int8_t> out);

}  // namespace uno::nn
