// NetworkValues for a spec with known answers: every weight 0 (scale 1), so
// a weighted layer's output is its bias alone (bias * input scale), which a
// test sets per layer to force an output (an expert's pose, a gate's
// choice, a keep or a drop). Every activation at `quant` unless set.
#pragma once

#include <cmath>
#include <cstring>
#include <deque>
#include <vector>

#include "core/prng.hpp"
#include "nn/kernels/reference/gru.hpp"
#include "nn/networks/build_graph.hpp"

namespace uno::nn::test {

class ConstantNetwork {
 public:
  ConstantNetwork(const ConstantNetwork&) = delete;  // values_ points into this object's buffers
  ConstantNetwork& operator=(const ConstantNetwork&) = delete;
  ConstantNetwork(const NetworkSpec& spec, QuantParams quant) : spec_(spec) {
    for (auto& q : values_.inputs) q = quant;
    for (std::int32_t i = 0; i < spec.layer_count; ++i) {
      const SpecLayer& l = spec.layers[static_cast<std::size_t>(i)];
      LayerValues& v = values_.layers[static_cast<std::size_t>(i)];
      v.output = quant;
      const Shape in = spec.tensor_shape(l.inputs[0]);
      const std::int64_t k2 = std::int64_t{l.kernel} * l.kernel;
      switch (l.kind) {
        case LayerKind::kConv2d: v.weights = block(l.output.c, k2 * in.c); break;
        case LayerKind::kDepthwiseConv2d: v.weights = block(in.c, k2); break;
        case LayerKind::kLinear: v.weights = block(l.output.c, in.elements()); break;
        case LayerKind::kGru:
          v.weights = block(kGruGates * l.output.c, in.elements());
          v.recurrent = block(kGruGates * l.output.c, l.output.c);
          break;
        default: break;
      }
    }
  }

  // The bias (accumulator units: input scale x 1) of row `row` of the layer named `name`.
  void set_bias(const char* name, std::int32_t row, std::int32_t value, bool recurrent = false) {
    LayerValues& v = values_.layers[static_cast<std::size_t>(index_of(name))];
    const_cast<std::int32_t*>((recurrent ? v.recurrent : v.weights).bias)[row] = value;
  }
  void set_output_quant(const char* name, QuantParams q) {
    values_.layers[static_cast<std::size_t>(index_of(name))].output = q;
  }
  void set_input_quant(std::int32_t input, QuantParams q) { values_.inputs[static_cast<std::size_t>(input)] = q; }
  // Weight w of row `row` (raw int8, scale 1).
  void set_weight(const char* name, std::int32_t row, std::int32_t per_row, std::int32_t col, std::int8_t w) {
    LayerValues& v = values_.layers[static_cast<std::size_t>(index_of(name))];
    const_cast<std::int8_t*>(v.weights.data)[row * per_row + col] = w;
  }

  // Every weight drawn from `prng` (int8 in [-127, 127], per-row scale
  // 0.0075 / sqrt(fan-in), which keeps activations inside their int8
  // range) and every bias within +-64: a network whose outputs depend on
  // every kernel's arithmetic, for the bit-identity hashes across
  // architectures. No answer is known any more.
  void randomise(Prng& prng) {
    for (std::size_t b = 0; b < bytes_.size(); ++b) {
      const std::size_t rows = scales_[b].size();
      const std::size_t per_row = bytes_[b].size() / rows;
      for (auto& w : bytes_[b]) w = static_cast<std::int8_t>(static_cast<std::int32_t>(prng.uniform(255)) - 127);
      for (auto& s : scales_[b]) s = 0.0075f / std::sqrt(static_cast<float>(per_row));
      for (auto& v : biases_[b]) v = static_cast<std::int32_t>(prng.uniform(129)) - 64;
    }
  }

  const NetworkValues& values() const { return values_; }
  const NetworkSpec& spec() const { return spec_; }

 private:
  std::int32_t index_of(const char* name) const {
    for (std::int32_t i = 0; i < spec_.layer_count; ++i) {
      if (std::strcmp(spec_.layers[static_cast<std::size_t>(i)].name, name) == 0) return i;
    }
    return -1;
  }
  Weights block(std::int64_t rows, std::int64_t per_row) {
    auto& w = bytes_.emplace_back(static_cast<std::size_t>(rows * per_row), std::int8_t{0});
    auto& s = scales_.emplace_back(static_cast<std::size_t>(rows), 1.0f);
    auto& b = biases_.emplace_back(static_cast<std::size_t>(rows), 0);
    return {w.data(), s.data(), b.data()};
  }

  NetworkSpec spec_;
  NetworkValues values_;
  std::deque<std::vector<std::int8_t>> bytes_;
  std::deque<std::vector<float>> scales_;
  std::deque<std::vector<std::int32_t>> biases_;
};

}  // namespace uno::nn::test
