#include "nn/kernels/reference/gru.hpp"

#include <cmath>
#include <cstddef>

#include "nn/kernels/reference/activation_lut.hpp"

namespace uno::nn::reference {
namespace {

std::int32_t dot_row(const std::int8_t* row, const std::int8_t* v, std::size_t n, std::int32_t zero_point) {
  std::int32_t acc = 0;
  for (std::size_t i = 0; i < n; ++i) acc += (static_cast<std::int32_t>(v[i]) - zero_point) * row[i];
  return acc;
}

// Row `row`'s pre-activation in Q.12: requantised accumulator plus bias.
std::int32_t gate_q12(const Weights& w, const QuantizedMultiplier* to_q12, std::size_t row, const std::int8_t* v,
                      std::size_t n, std::int32_t zero_point) {
  const std::int32_t acc = dot_row(w.data + row * n, v, n, zero_point) + (w.bias != nullptr ? w.bias[row] : 0);
  return multiply_by_quantized_multiplier(acc, to_q12[row]);
}

std::int32_t sum_sat(std::int64_t a, std::int64_t b) { return clamp_i32(a + b, INT32_MIN, INT32_MAX); }

double dot_row_float(const Weights& w, std::size_t row, const float* v, std::size_t n, float bias_scale) {
  const float scale = w.scales[row];
  double acc = w.bias != nullptr ? static_cast<double>(w.bias[row]) * bias_scale * scale : 0.0;
  for (std::size_t i = 0; i < n; ++i) acc += static_cast<double>(v[i]) * (w.data[row * n + i] * scale);
  return acc;
}

double sigmoid(double v) { return 1.0 / (1.0 + std::exp(-v)); }

}  // namespace

void gru_cell(const Int8In& x, const std::int8_t* h, const GruWeights& w, const GruRequant& rq, std::int32_t units,
              std::int8_t* h_out) {
  const auto n_x = static_cast<std::size_t>(x.shape.elements());
  const auto n_h = static_cast<std::size_t>(units);
  for (std::size_t j = 0; j < n_h; ++j) {
    std::int32_t ax[kGruGates];
    std::int32_t ah[kGruGates];
    for (std::size_t g = 0; g < kGruGates; ++g) {
      ax[g] = gate_q12(w.input, rq.input_to_q12, g * n_h + j, x.data, n_x, x.zero_point);
      ah[g] = gate_q12(w.recurrent, rq.recurrent_to_q12, g * n_h + j, h, n_h, 0);
    }
    const std::int64_t r = sigmoid_q15(sum_sat(ax[0], ah[0]));
    const std::int64_t z = sigmoid_q15(sum_sat(ax[1], ah[1]));
    const std::int64_t reset_h = rounding_divide_by_pot64(r * ah[2], kLutOutputFracBits);
    const std::int64_t n = tanh_q15(sum_sat(ax[2], reset_h));
    const std::int64_t h_q15 = static_cast<std::int64_t>(h[j]) * 256;  // Q0.7 -> Q0.15
    const std::int64_t blend = n + rounding_divide_by_pot64(z * (h_q15 - n), kLutOutputFracBits);
    h_out[j] = static_cast<std::int8_t>(clamp_i32(rounding_divide_by_pot64(blend, 8), -128, 127));
  }
}

void gru_cell_float(const FloatIn& x, const float* h, const GruWeights& w, float x_scale, std::int32_t units,
                    float* h_out) {
  const auto n_x = static_cast<std::size_t>(x.shape.elements());
  const auto n_h = static_cast<std::size_t>(units);
  for (std::size_t j = 0; j < n_h; ++j) {
    double ax[kGruGates];
    double ah[kGruGates];
    for (std::size_t g = 0; g < kGruGates; ++g) {
      ax[g] = dot_row_float(w.input, g * n_h + j, x.data, n_x, x_scale);
      ah[g] = dot_row_float(w.recurrent, g * n_h + j, h, n_h, kGruStateScale);
    }
    const double r = sigmoid(ax[0] + ah[0]);
    const double z = sigmoid(ax[1] + ah[1]);
    const double n = std::tanh(ax[2] + r * ah[2]);
    h_out[j] = static_cast<float>((1.0 - z) * n + z * h[j]);
  }
}

}  // namespace uno::nn::reference
