// A small encoder-like network that chains every layer kind: conv 3x3
// stride 2, depthwise 3x3, conv 1x1, max and average pooling, concatenation
// (of differently scaled branches), conv 3x3, local correlation, global
// average, linear, GRU. Random weights (no bias, so the float reference does
// not depend on the activations' scales), activation scales calibrated from
// a float run like post-training quantisation. Shared by tests and bench.
#pragma once

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "random_model.hpp"

namespace uno::nn::test {

struct NetworkShape {
  std::int32_t height = 32;
  std::int32_t width = 40;
  std::int32_t channels = 8;
  std::int32_t max_displacement = 2;
  std::int32_t gru_units = 12;
};

class TestNetwork {
 public:
  explicit TestNetwork(std::uint64_t seed, NetworkShape shape = {}) : rw_(seed), s_(shape) {
    const std::int32_t c = s_.channels;
    const auto uc = static_cast<std::size_t>(c);
    conv1_ = no_bias(rw_.make(uc, 9, fan_in_scale(9)));
    dw_ = no_bias(rw_.make(uc, 9, fan_in_scale(9)));
    conv2_ = no_bias(rw_.make(2 * uc, uc, fan_in_scale(c)));
    conv3_ = no_bias(rw_.make(2 * uc, 9 * 4 * uc, fan_in_scale(36 * c)));
    conv4_ = no_bias(rw_.make(2 * uc, 9 * 4 * uc, fan_in_scale(36 * c)));
    const std::int32_t corr_c = (2 * s_.max_displacement + 1) * (2 * s_.max_displacement + 1);
    fc_ = no_bias(rw_.make(16, static_cast<std::size_t>(corr_c), fan_in_scale(corr_c)));
    const auto rows = static_cast<std::size_t>(3 * s_.gru_units);
    // The descriptor is ~0.01 in size: input weights that bring it to the gates' working range.
    gru_ = {no_bias(rw_.make(rows, 16, 200.0f * fan_in_scale(16))),
            no_bias(rw_.make(rows, static_cast<std::size_t>(s_.gru_units), 2.0f * fan_in_scale(s_.gru_units)))};
    build(std::vector<QuantParams>(kMaxTensors, QuantParams{}));
    calibrate();
  }

  const Graph& graph() const { return graph_; }
  std::int32_t image() const { return image_; }
  std::int32_t state() const { return state_; }
  std::int32_t descriptor() const { return graph_.outputs()[0]; }
  std::int32_t next_state() const { return graph_.outputs()[1]; }

 private:
  static constexpr QuantParams kImageQuant{1.0f / 128.0f, 0};
  static constexpr int kCalibrationImages = 16;
  static constexpr float kRangeMargin = 1.25f;

  static Weights no_bias(Weights w) { return {w.data, w.scales, nullptr}; }
  // Keeps a layer's output about as large as its input (uniform int8 weights: sigma ~ 73 * scale).
  static float fan_in_scale(std::int32_t n) { return 1.0f / (73.0f * std::sqrt(static_cast<float>(n))); }

  void build(const std::vector<QuantParams>& q) {
    graph_ = Graph{};
    image_ = graph_.add_input(Shape{s_.height, s_.width, 1}, kImageQuant);
    state_ = graph_.add_input(Shape{1, 1, s_.gru_units}, kGruStateQuant);
    // The quantisation of the tensor the next add_* call creates.
    auto next = [&] { return q[graph_.tensors().size()]; };
    const std::int32_t c = s_.channels;
    const auto c1 = graph_.add_conv2d(image_, c, ConvGeometry{3, 2, 1}, Activation::kRelu, conv1_, next());
    const auto d1 = graph_.add_depthwise_conv2d(c1, ConvGeometry{3, 1, 1}, Activation::kRelu6, dw_, next());
    const auto c2 = graph_.add_conv2d(d1, 2 * c, ConvGeometry{1, 1, 0}, Activation::kNone, conv2_, next());
    const auto p1 = graph_.add_max_pool(c2, PoolGeometry{2, 2, 0});
    const auto a1 = graph_.add_average_pool(d1, PoolGeometry{2, 2, 0});
    const auto a2 = graph_.add_average_pool(d1, PoolGeometry{3, 2, 1});
    const std::int32_t parts[] = {p1, a1, a2};
    const auto cat = graph_.add_concatenation(parts, next());
    const auto f1 = graph_.add_conv2d(cat, 2 * c, ConvGeometry{3, 1, 1}, Activation::kRelu, conv3_, next());
    const auto f2 = graph_.add_conv2d(cat, 2 * c, ConvGeometry{3, 1, 1}, Activation::kRelu, conv4_, next());
    const auto corr = graph_.add_correlation(f1, f2, s_.max_displacement, next());
    const auto pooled = graph_.add_global_average_pool(corr, next());
    const auto fc = graph_.add_linear(pooled, 16, Activation::kRelu, fc_, next());
    const auto h = graph_.add_gru(fc, state_, s_.gru_units, gru_);
    graph_.mark_output(fc);
    graph_.mark_output(h);
  }

  // Each activation's scale and zero point from its float range on random images.
  void calibrate() {
    FloatRunner f;
    (void)f.configure(graph_);
    std::vector<float> lo(kMaxTensors, 0.0f);
    std::vector<float> hi(kMaxTensors, 0.0f);
    std::vector<std::int8_t> bytes(static_cast<std::size_t>(graph_.tensor(image_).shape.elements()));
    for (int run = 0; run < kCalibrationImages; ++run) {
      fill_random(bytes, rw_.prng());
      dequantize(bytes, kImageQuant, f.tensor(image_));
      for (auto& v : f.tensor(state_)) v = 0.0f;
      f.invoke();
      for (std::size_t t = 0; t < graph_.tensors().size(); ++t) {
        for (const float v : f.tensor(static_cast<std::int32_t>(t))) {
          lo[t] = std::min(lo[t], v);
          hi[t] = std::max(hi[t], v);
        }
      }
    }
    std::vector<QuantParams> q(kMaxTensors, QuantParams{});
    for (std::size_t t = 0; t < graph_.tensors().size(); ++t) {
      // A margin beyond the calibration images' range: other images go further.
      lo[t] *= kRangeMargin;
      hi[t] *= kRangeMargin;
      const float scale = std::max(hi[t] - lo[t], 1e-6f) / 255.0f;
      q[t] = {scale, std::clamp(static_cast<std::int32_t>(std::lround(-128.0 - lo[t] / scale)), -128, 127)};
    }
    build(q);
  }

  RandomWeights rw_;
  NetworkShape s_;
  Weights conv1_, dw_, conv2_, conv3_, conv4_, fc_;
  GruWeights gru_;
  Graph graph_;
  std::int32_t image_ = -1;
  std::int32_t state_ = -1;
};

}  // namespace uno::nn::test
