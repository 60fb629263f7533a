#include "train/quantise_network.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "nn/kernels/reference/gru.hpp"

namespace uno::train {
namespace {

// The scale of an all-zero channel (the loader wants a positive one): as
// if its largest weight were 1, so that its bias still fits an int32.
constexpr double kZeroChannelMaxAbs = 1.0;

// rows: [rows, per_row] float, row-major in the engine's layout.
nn::Weights quantise_rows(const torch::Tensor& rows, const torch::Tensor& bias, double input_scale,
                          QuantisedNetwork& out) {
  const auto w = rows.detach().to(torch::kFloat64).contiguous();
  const std::int64_t n = w.size(0);
  const std::int64_t per_row = w.size(1);
  auto& data = out.weights.emplace_back(static_cast<std::size_t>(n * per_row));
  auto& scales = out.scales.emplace_back(static_cast<std::size_t>(n));
  const auto a = w.accessor<double, 2>();
  for (std::int64_t r = 0; r < n; ++r) {
    double max_abs = 0.0;
    for (std::int64_t i = 0; i < per_row; ++i) max_abs = std::max(max_abs, std::abs(a[r][i]));
    scales[static_cast<std::size_t>(r)] = static_cast<float>((max_abs > 0.0 ? max_abs : kZeroChannelMaxAbs) / 127.0);
    const double s = scales[static_cast<std::size_t>(r)];
    for (std::int64_t i = 0; i < per_row; ++i) {
      data[static_cast<std::size_t>(r * per_row + i)] = static_cast<std::int8_t>(
          std::clamp(std::round(a[r][i] / s), -127.0, 127.0));
    }
  }
  nn::Weights q{data.data(), scales.data(), nullptr};
  if (!bias.defined()) return q;
  const auto b = bias.detach().to(torch::kFloat64).contiguous();
  auto& ints = out.biases.emplace_back(static_cast<std::size_t>(n));
  constexpr double kLimit = static_cast<double>(std::numeric_limits<std::int32_t>::max());
  for (std::int64_t r = 0; r < n; ++r) {
    const double v = std::round(b[r].item<double>() / (input_scale * scales[static_cast<std::size_t>(r)]));
    ints[static_cast<std::size_t>(r)] = static_cast<std::int32_t>(std::clamp(v, -kLimit, kLimit));
  }
  q.bias = ints.data();
  return q;
}

// Depthwise: rows per channel, stored [k][k][c] (the transpose of [c][k*k]).
nn::Weights quantise_depthwise(const torch::Tensor& w, const torch::Tensor& bias, double input_scale,
                               QuantisedNetwork& out) {
  const std::int64_t c = w.size(0);
  const std::int64_t taps = w.size(2) * w.size(3);
  nn::Weights q = quantise_rows(w.reshape({c, taps}), bias, input_scale, out);
  std::vector<std::int8_t>& data = out.weights.back();
  const std::vector<std::int8_t> by_channel = data;
  for (std::int64_t t = 0; t < taps; ++t) {
    for (std::int64_t ch = 0; ch < c; ++ch) {
      data[static_cast<std::size_t>(t * c + ch)] = by_channel[static_cast<std::size_t>(ch * taps + t)];
    }
  }
  return q;
}

bool keeps_input_quant(nn::LayerKind kind) {
  return kind == nn::LayerKind::kMaxPool || kind == nn::LayerKind::kAveragePool || kind == nn::LayerKind::kUpsample2x ||
         kind == nn::LayerKind::kGridPool;
}

void quantise_layer(const SpecModuleImpl& module, std::size_t i, QuantisedNetwork& out) {
  const nn::SpecLayer& layer = out.spec.layers[i];
  const auto& p = module.layer_parameters(i);
  const double in_scale = out.tensor_quant[static_cast<std::size_t>(layer.inputs[0])].scale;
  nn::LayerValues& v = out.values.layers[i];
  switch (layer.kind) {
    case nn::LayerKind::kConv2d:
      // torch [O, I, k, k] -> the engine's [O][k][k][I].
      v.weights = quantise_rows(p[0].permute({0, 2, 3, 1}).reshape({p[0].size(0), -1}), p[1], in_scale, out);
      break;
    case nn::LayerKind::kDepthwiseConv2d: v.weights = quantise_depthwise(p[0], p[1], in_scale, out); break;
    case nn::LayerKind::kLinear: v.weights = quantise_rows(p[0], p[1], in_scale, out); break;
    case nn::LayerKind::kGru:
      v.weights = quantise_rows(p[0], p[2], in_scale, out);
      v.recurrent = quantise_rows(p[1], p[3], nn::kGruStateScale, out);
      break;
    default: break;
  }
}

}  // namespace

std::unique_ptr<QuantisedNetwork> quantise_network(const SpecModuleImpl& module, const ActivationRecorder& recorder,
                                                   RangeStatistic statistic, const InputQuants& input_quant) {
  auto out = std::make_unique<QuantisedNetwork>();
  out->spec = module.spec();
  const nn::NetworkSpec& spec = out->spec;
  const std::string name = spec.name;
  out->tensor_quant.resize(static_cast<std::size_t>(spec.tensor_count()));
  for (std::int32_t i = 0; i < spec.input_count; ++i) {
    const auto k = static_cast<std::size_t>(i);
    nn::QuantParams q = nn::kGruStateQuant;
    if (!spec.inputs[k].gru_state) {
      q = input_quant[k] ? *input_quant[k] : activation_quant(recorder.range(name, i, statistic));
    }
    out->values.inputs[k] = out->tensor_quant[k] = q;
  }
  for (std::int32_t i = 0; i < spec.layer_count; ++i) {
    const nn::SpecLayer& layer = spec.layers[static_cast<std::size_t>(i)];
    const auto t = static_cast<std::size_t>(spec.input_count + i);
    nn::QuantParams q;
    if (keeps_input_quant(layer.kind)) {
      q = out->tensor_quant[static_cast<std::size_t>(layer.inputs[0])];
    } else if (layer.kind == nn::LayerKind::kGru) {
      q = nn::kGruStateQuant;
    } else {
      q = activation_quant(recorder.range(name, static_cast<std::int32_t>(t), statistic));
    }
    out->tensor_quant[t] = q;
    out->values.layers[static_cast<std::size_t>(i)].output = q;
    quantise_layer(module, static_cast<std::size_t>(i), *out);
  }
  return out;
}

}  // namespace uno::train
