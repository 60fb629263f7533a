// GRU cell (PyTorch's gate order and equations):
//   r = sigmoid(W_ir x + b_ir + W_hr h + b_hr)
//   z = sigmoid(W_iz x + b_iz + W_hz h + b_hz)
//   n = tanh(W_in x + b_in + r * (W_hn h + b_hn))
//   h' = (1 - z) * n + z * h
// x is any int8 tensor; the state h is int8 with the fixed quantisation
// scale 1/128, zero point 0 (h stays in (-1, 1): tanh and convex blends).
// Weights: input [3 * units][inputs], recurrent [3 * units][units], rows r,
// z, n, symmetric per row; biases at x_scale * w_scale and w_scale / 128.
// Inside: int32 accumulators, pre-activations in Q.12 (int32), gates in
// Q0.15 from the lookup tables, the blend in Q0.15, then round to Q0.7.
#pragma once

#include <cstdint>

#include "nn/fixed_point.hpp"
#include "nn/op_params.hpp"
#include "nn/tensor.hpp"

namespace uno::nn {

inline constexpr float kGruStateScale = 1.0f / 128.0f;
inline constexpr QuantParams kGruStateQuant{kGruStateScale, 0};
inline constexpr int kGruGates = 3;

struct GruWeights {
  Weights input;
  Weights recurrent;
};

}  // namespace uno::nn

namespace uno::nn::reference {

// to_q12: per row, accumulator -> Q.12 pre-activation; 3 * units each.
struct GruRequant {
  const QuantizedMultiplier* input_to_q12 = nullptr;
  const QuantizedMultiplier* recurrent_to_q12 = nullptr;
};

void gru_cell(const Int8In& x, const std::int8_t* h, const GruWeights& w, const GruRequant& rq, std::int32_t units,
              std::int8_t* h_out);

void gru_cell_float(const FloatIn& x, const float* h, const GruWeights& w, float x_scale, std::int32_t units,
                    float* h_out);

}  // namespace uno::nn::reference
