// GateRunner: the gate Theta on one pair: the pair's correlation volume, the
// GRU state and the geometric expert's confidence -> N + 1 logits -> the
// hard argmax (the Gumbel-Softmax's noise-free limit; ties go to the lower
// index, so the geometric expert wins a tie). choose() allocates nothing.
#pragma once

#include <array>
#include <cstdint>
#include <span>

#include "nn/networks/gate.hpp"
#include "nn/networks/network_runner.hpp"

namespace uno::nn {

// The geometric expert's confidence on the pair, as the gate reads it.
struct GeometricConfidence {
  std::int32_t inlier_count = 0;
  double inlier_ratio = 0.0;  // 0 .. 1
  double parallax_px = 0.0;   // median, frame px
  bool essential = false;     // GRIC chose the essential matrix over the homography
};

// The gate's geometric input: inliers / 100, ratio, parallax / 10, essential (1 / 0).
std::array<float, networks::kGeometricFeatures> encode_geometric(const GeometricConfidence& c);

class GateRunner {
 public:
  Status configure(const NetworkValues& gate, std::int32_t learned_experts, const TensorDesc& volume);
  // The chosen expert, 0 (geometric) .. learned_experts; -1 on a size mismatch.
  std::int32_t choose(std::span<const std::int8_t> volume, std::span<const std::int8_t> state,
                      const GeometricConfidence& geometric);
  // The logits of the last choose(), int8 at logits_quant().
  std::span<const std::int8_t> logits() const { return runner_.output(0); }
  const QuantParams& logits_quant() const { return runner_.output_desc(0).quant; }

 private:
  NetworkRunner runner_;
};

// Index of the largest value, the first one on a tie.
std::int32_t hard_argmax(std::span<const std::int8_t> logits);

}  // namespace uno::nn
