// Random layers for the int8-vs-float tests: weights, scales and biases
// drawn from a seeded Prng and owned here, and the measurement of the
// int8 output's error against the float reference in output LSBs.
#pragma once

#include <cmath>
#include <cstdint>
#include <deque>
#include <vector>

#include "core/prng.hpp"
#include "nn/float_runner.hpp"
#include "nn/graph.hpp"
#include "nn/interpreter.hpp"

namespace uno::nn::test {

class RandomWeights {
 public:
  explicit RandomWeights(std::uint64_t seed) : prng_(seed) {}

  // rows x per_row int8 weights, one scale per row in [0.5, 1.5] * scale,
  // biases up to `bias_range` accumulator units.
  Weights make(std::size_t rows, std::size_t per_row, float scale, std::int32_t bias_range = 0) {
    auto& w = bytes_.emplace_back(rows * per_row);
    for (auto& v : w) v = static_cast<std::int8_t>(static_cast<std::int32_t>(prng_.uniform(255)) - 127);
    auto& s = scales_.emplace_back(rows);
    for (auto& v : s) v = scale * static_cast<float>(0.5 + prng_.uniform01());
    auto& b = biases_.emplace_back(rows);
    for (auto& v : b)
      v = static_cast<std::int32_t>(prng_.uniform(static_cast<std::uint32_t>(2 * bias_range + 1))) - bias_range;
    return {w.data(), s.data(), b.data()};
  }

  Prng& prng() { return prng_; }

 private:
  Prng prng_;
  // deque: growing it keeps earlier vectors (and the pointers into them) in place.
  std::deque<std::vector<std::int8_t>> bytes_;
  std::deque<std::vector<float>> scales_;
  std::deque<std::vector<std::int32_t>> biases_;
};

// An output scale that puts a sum of n products of full-range int8 values
// at about 3 standard deviations of the output's range.
inline float output_scale_for(std::size_t n, float in_scale, float w_scale) {
  const double sigma = std::sqrt(static_cast<double>(n)) * (128.0 / std::sqrt(3.0)) * (127.0 / std::sqrt(3.0));
  return static_cast<float>(3.0 * sigma * in_scale * w_scale / 127.0);
}

inline void fill_random(std::span<std::int8_t> data, Prng& prng, std::int32_t lo = -128, std::int32_t hi = 127) {
  for (auto& v : data)
    v = static_cast<std::int8_t>(lo + static_cast<std::int32_t>(prng.uniform(static_cast<std::uint32_t>(hi - lo + 1))));
}

struct ErrorStats {
  double max_lsb = 0.0;
  double mean_lsb = 0.0;
  std::size_t values = 0;
};

// Fills every graph input with random int8 (GRU states within [-127, 127]),
// runs the int8 interpreter and the float reference on the same dequantised
// inputs, and measures |int8 - float| on the first output in output LSBs;
// the float value is first clamped to the int8 range (saturation is not error).
inline ErrorStats int8_vs_float(const Graph& graph, Prng& prng) {
  Interpreter q;
  FloatRunner f;
  if (!q.configure(graph).ok() || !f.configure(graph).ok()) return {1e9, 1e9, 0};
  for (const std::int32_t t : graph.inputs()) {
    fill_random(q.tensor(t), prng, -127, 127);
    dequantize(q.tensor(t), graph.tensor(t).quant, f.tensor(t));
  }
  if (!q.invoke().ok()) return {1e9, 1e9, 0};
  f.invoke();
  const std::int32_t out = graph.outputs()[0];
  const QuantParams p = graph.tensor(out).quant;
  const double lo = p.scale * (-128.0 - p.zero_point);
  const double hi = p.scale * (127.0 - p.zero_point);
  ErrorStats stats;
  const auto qv = q.tensor(out);
  const auto fv = f.tensor(out);
  for (std::size_t i = 0; i < qv.size(); ++i) {
    const double ref = std::fmin(std::fmax(static_cast<double>(fv[i]), lo), hi);
    const double err = std::fabs(p.scale * (qv[i] - p.zero_point) - ref) / p.scale;
    stats.max_lsb = std::fmax(stats.max_lsb, err);
    stats.mean_lsb += err;
  }
  stats.values = qv.size();
  stats.mean_lsb /= static_cast<double>(qv.size());
  return stats;
}

}  // namespace uno::nn::test
