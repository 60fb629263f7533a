#include "nn/kernels/reference/fully_connected.hpp"

#include <cstddef>

namespace uno::nn::reference {

void fully_connected(const Int8In& in, const std::int8_t* weights, const std::int32_t* bias, const ChannelRequant& rq,
                     const Int8Out& out) {
  const auto n = static_cast<std::size_t>(in.shape.elements());
  const auto units = static_cast<std::size_t>(out.shape.elements());
  for (std::size_t u = 0; u < units; ++u) {
    const std::int8_t* row = weights + u * n;
    std::int32_t acc = bias != nullptr ? bias[u] : 0;
    for (std::size_t i = 0; i < n; ++i) acc += (static_cast<std::int32_t>(in.data[i]) - in.zero_point) * row[i];
    out.data[u] = requantize(acc, rq.multipliers[u], rq.zero_point, rq.range);
  }
}

void fully_connected_float(const FloatIn& in, const Weights& w, float input_scale, Activation act,
                           const FloatOut& out) {
  const auto n = static_cast<std::size_t>(in.shape.elements());
  const auto units = static_cast<std::size_t>(out.shape.elements());
  for (std::size_t u = 0; u < units; ++u) {
    const std::int8_t* row = w.data + u * n;
    const float scale = w.scales[u];
    double acc = w.bias != nullptr ? static_cast<double>(w.bias[u]) * input_scale * scale : 0.0;
    for (std::size_t i = 0; i < n; ++i) acc += static_cast<double>(in.data[i]) * (row[i] * scale);
    out.data[u] = apply_activation(static_cast<float>(acc), act);
  }
}

}  // namespace uno::nn::reference
