#include "train/spec_module.hpp"

#include <cmath>
#include <limits>
#include <string>

#include "nn/kernels/reference/gru.hpp"

namespace uno::train {
namespace F = torch::nn::functional;
using torch::indexing::Slice;

namespace {

std::int64_t elements(const nn::Shape& s) { return s.elements(); }

torch::Tensor activate(const torch::Tensor& x, nn::Activation act) {
  switch (act) {
    case nn::Activation::kNone: return x;
    case nn::Activation::kRelu: return torch::relu(x);
    case nn::Activation::kRelu6: return torch::clamp(x, 0.0, 6.0);
  }
  return x;
}

// NCHW -> [B, H*W*C] in the engine's h, w, c order.
torch::Tensor flatten_hwc(const torch::Tensor& x) { return x.permute({0, 2, 3, 1}).reshape({x.size(0), -1}); }

torch::Tensor as_vector_map(const torch::Tensor& v) { return v.reshape({v.size(0), v.size(1), 1, 1}); }

// PyTorch's default initialisation of conv and linear layers.
torch::Tensor kaiming_weight(std::vector<std::int64_t> sizes) {
  auto w = torch::empty(sizes);
  torch::nn::init::kaiming_uniform_(w, std::sqrt(5.0));
  return w;
}

torch::Tensor uniform_tensor(std::vector<std::int64_t> sizes, double bound) {
  return torch::empty(sizes).uniform_(-bound, bound);
}

// Pools whose padded taps are skipped, for any padding the graph accepts
// (torch's own pools take at most half the kernel).
torch::Tensor max_pool(const torch::Tensor& x, const nn::PoolGeometry& g) {
  const auto padded =
      g.pad == 0
          ? x
          : F::pad(x, F::PadFuncOptions({g.pad, g.pad, g.pad, g.pad}).value(-std::numeric_limits<float>::infinity()));
  return F::max_pool2d(padded, F::MaxPool2dFuncOptions(g.kernel).stride(g.stride));
}

torch::Tensor average_pool(const torch::Tensor& x, const nn::PoolGeometry& g) {
  const auto options = F::AvgPool2dFuncOptions(g.kernel).stride(g.stride);
  if (g.pad == 0) return F::avg_pool2d(x, options);
  const auto pad = F::PadFuncOptions({g.pad, g.pad, g.pad, g.pad});
  const auto ones = torch::ones({1, 1, x.size(2), x.size(3)}, x.options());
  return F::avg_pool2d(F::pad(x, pad), options) / F::avg_pool2d(F::pad(ones, pad), options);
}

torch::Tensor gru_cell(const torch::Tensor& x, const torch::Tensor& h, const std::vector<torch::Tensor>& p) {
  auto gi = torch::matmul(x, p[0].t());
  auto gh = torch::matmul(h, p[1].t());
  if (p[2].defined()) gi = gi + p[2];
  if (p[3].defined()) gh = gh + p[3];
  const auto i = gi.chunk(3, 1);
  const auto r_h = gh.chunk(3, 1);
  const auto r = torch::sigmoid(i[0] + r_h[0]);
  const auto z = torch::sigmoid(i[1] + r_h[1]);
  const auto n = torch::tanh(i[2] + r * r_h[2]);
  return (1 - z) * n + z * h;
}

torch::Tensor dequantised_bias(const nn::Weights& w, std::int64_t rows, float input_scale) {
  auto b = torch::empty({rows});
  for (std::int64_t r = 0; r < rows; ++r) {
    b[r] = static_cast<double>(w.bias[r]) * input_scale * w.scales[r];
  }
  return b;
}

}  // namespace

torch::Tensor dequantised_rows(const nn::Weights& w, std::int64_t rows, std::int64_t per_row) {
  auto out = torch::empty({rows, per_row});
  auto a = out.accessor<float, 2>();
  for (std::int64_t r = 0; r < rows; ++r) {
    for (std::int64_t i = 0; i < per_row; ++i) a[r][i] = static_cast<float>(w.data[r * per_row + i]) * w.scales[r];
  }
  return out;
}

torch::Tensor local_correlation(const torch::Tensor& a, const torch::Tensor& b, std::int32_t max_displacement) {
  const std::int64_t d = max_displacement;
  const std::int64_t h = a.size(2);
  const std::int64_t w = a.size(3);
  const auto padded = F::pad(b, F::PadFuncOptions({d, d, d, d}));
  std::vector<torch::Tensor> planes;
  for (std::int64_t dy = -d; dy <= d; ++dy) {
    for (std::int64_t dx = -d; dx <= d; ++dx) {
      const auto shifted = padded.index({Slice(), Slice(), Slice(d + dy, d + dy + h), Slice(d + dx, d + dx + w)});
      planes.push_back((a * shifted).mean(1));
    }
  }
  return torch::stack(planes, 1);
}

SpecModuleImpl::SpecModuleImpl(const nn::NetworkSpec& spec) : spec_(spec) {
  TORCH_CHECK(spec_.status.ok(), "network definition '", spec_.name, "' is invalid: ", spec_.status.what);
  params_.resize(spec_.layer_list().size());
  for (std::size_t i = 0; i < params_.size(); ++i) register_layer(i);
}

void SpecModuleImpl::register_layer(std::size_t index) {
  const nn::SpecLayer& layer = spec_.layers[index];
  const nn::Shape in = spec_.tensor_shape(layer.inputs[0]);
  const nn::Shape out = layer.output;
  const std::string name = layer.name;
  auto& p = params_[index];
  const auto add = [&](const char* suffix, torch::Tensor t) { p.push_back(register_parameter(name + suffix, t)); };
  const auto add_bias = [&](const char* suffix, std::int64_t rows, std::int64_t fan_in) {
    if (layer.bias) {
      add(suffix, uniform_tensor({rows}, 1.0 / std::sqrt(static_cast<double>(fan_in))));
    } else {
      p.emplace_back();
    }
  };
  const std::int64_t k = layer.kernel;
  switch (layer.kind) {
    case nn::LayerKind::kConv2d:
      add("_weight", kaiming_weight({out.c, in.c, k, k}));
      add_bias("_bias", out.c, in.c * k * k);
      break;
    case nn::LayerKind::kDepthwiseConv2d:
      add("_weight", kaiming_weight({in.c, 1, k, k}));
      add_bias("_bias", in.c, k * k);
      break;
    case nn::LayerKind::kLinear:
      add("_weight", kaiming_weight({out.c, elements(in)}));
      add_bias("_bias", out.c, elements(in));
      break;
    case nn::LayerKind::kGru: {
      const double bound = 1.0 / std::sqrt(static_cast<double>(out.c));
      add("_w_ih", uniform_tensor({3 * out.c, elements(in)}, bound));
      add("_w_hh", uniform_tensor({3 * out.c, out.c}, bound));
      add_bias("_b_ih", 3 * out.c, out.c);
      add_bias("_b_hh", 3 * out.c, out.c);
      break;
    }
    default: break;  // no parameters
  }
}

torch::Tensor SpecModuleImpl::run_layer(std::size_t index, const std::vector<torch::Tensor>& values) const {
  const nn::SpecLayer& layer = spec_.layers[index];
  const auto& x = values[static_cast<std::size_t>(layer.inputs[0])];
  const auto& p = params_[index];
  const auto conv = [&](std::int64_t groups) {
    return F::conv2d(x, p[0], F::Conv2dFuncOptions().bias(p[1]).stride(layer.stride).padding(layer.pad).groups(groups));
  };
  const nn::PoolGeometry pool{layer.kernel, layer.stride, layer.pad};
  switch (layer.kind) {
    case nn::LayerKind::kConv2d: return activate(conv(1), layer.activation);
    case nn::LayerKind::kDepthwiseConv2d: return activate(conv(x.size(1)), layer.activation);
    case nn::LayerKind::kLinear:
      return as_vector_map(activate(F::linear(flatten_hwc(x), p[0], p[1]), layer.activation));
    case nn::LayerKind::kMaxPool: return max_pool(x, pool);
    case nn::LayerKind::kAveragePool: return average_pool(x, pool);
    case nn::LayerKind::kGlobalAveragePool: return x.mean({2, 3}, true);
    case nn::LayerKind::kGridPool:
      return F::adaptive_avg_pool2d(x, F::AdaptiveAvgPool2dFuncOptions({layer.output.h, layer.output.w}));
    case nn::LayerKind::kUpsample2x:
      return F::interpolate(x, F::InterpolateFuncOptions()
                                   .size(std::vector<std::int64_t>{2 * x.size(2), 2 * x.size(3)})
                                   .mode(torch::kNearest));
    case nn::LayerKind::kConcatenation: {
      std::vector<torch::Tensor> parts;
      for (std::int32_t k = 0; k < layer.input_count; ++k) {
        parts.push_back(values[static_cast<std::size_t>(layer.inputs[static_cast<std::size_t>(k)])]);
      }
      return torch::cat(parts, 1);
    }
    case nn::LayerKind::kGru: {
      const auto& h = values[static_cast<std::size_t>(layer.inputs[1])];
      return as_vector_map(gru_cell(flatten_hwc(x), h.reshape({h.size(0), -1}), p));
    }
    case nn::LayerKind::kCorrelation:
      return local_correlation(x, values[static_cast<std::size_t>(layer.inputs[1])], layer.max_displacement);
  }
  TORCH_CHECK(false, "SpecModule: layer '", layer.name, "' has a kind the trainer does not know (",
              static_cast<int>(layer.kind), ")");
}

std::vector<torch::Tensor> SpecModuleImpl::forward_all(const std::vector<torch::Tensor>& inputs) {
  TORCH_CHECK(inputs.size() == spec_.input_list().size(), spec_.name, ": ", spec_.input_list().size(),
              " inputs expected, ", inputs.size(), " given");
  std::vector<torch::Tensor> values(static_cast<std::size_t>(spec_.tensor_count()));
  for (std::size_t i = 0; i < inputs.size(); ++i) {
    const nn::Shape s = spec_.inputs[i].shape;
    TORCH_CHECK(inputs[i].dim() == 4 && inputs[i].size(1) == s.c, spec_.name, ": input '", spec_.inputs[i].name,
                "' must be [B, ", s.c, ", H, W], got ", inputs[i].sizes());
    values[i] = inputs[i];
  }
  for (std::size_t i = 0; i < params_.size(); ++i) values[inputs.size() + i] = run_layer(i, values);
  if (observer_) observer_(spec_, values);
  return values;
}

std::vector<torch::Tensor> SpecModuleImpl::forward(const std::vector<torch::Tensor>& inputs) {
  const auto values = forward_all(inputs);
  std::vector<torch::Tensor> outputs;
  for (const std::int32_t t : spec_.output_list()) outputs.push_back(values[static_cast<std::size_t>(t)]);
  return outputs;
}

void SpecModuleImpl::load_dequantised(const nn::Graph& graph) {
  torch::NoGradGuard no_grad;
  for (std::size_t i = 0; i < graph.layers().size(); ++i) {
    const nn::Layer& layer = graph.layers()[i];
    TORCH_CHECK(layer.kind == spec_.layers[i].kind, spec_.name, ": graph layer ", i, " is not the spec's");
    const nn::Shape in = graph.tensor(layer.inputs[0]).shape;
    const float in_scale = graph.tensor(layer.inputs[0]).quant.scale;
    auto& p = params_[i];
    const std::int64_t k = layer.conv.kernel;
    switch (layer.kind) {
      case nn::LayerKind::kConv2d: {
        const std::int64_t o = p[0].size(0);
        p[0].copy_(dequantised_rows(layer.weights, o, k * k * in.c).view({o, k, k, in.c}).permute({0, 3, 1, 2}));
        if (p[1].defined()) p[1].copy_(dequantised_bias(layer.weights, o, in_scale));
        break;
      }
      case nn::LayerKind::kDepthwiseConv2d: {
        // [k][k][c] with one scale per channel: the transpose of a [c][k*k] row layout.
        auto w = torch::empty({k * k, in.c});
        for (std::int64_t t = 0; t < k * k; ++t) {
          for (std::int64_t c = 0; c < in.c; ++c) w[t][c] = layer.weights.data[t * in.c + c] * layer.weights.scales[c];
        }
        p[0].copy_(w.t().reshape({in.c, 1, k, k}));
        if (p[1].defined()) p[1].copy_(dequantised_bias(layer.weights, in.c, in_scale));
        break;
      }
      case nn::LayerKind::kLinear:
        p[0].copy_(dequantised_rows(layer.weights, p[0].size(0), p[0].size(1)));
        if (p[1].defined()) p[1].copy_(dequantised_bias(layer.weights, p[0].size(0), in_scale));
        break;
      case nn::LayerKind::kGru:
        p[0].copy_(dequantised_rows(layer.weights, p[0].size(0), p[0].size(1)));
        p[1].copy_(dequantised_rows(layer.recurrent, p[1].size(0), p[1].size(1)));
        if (p[2].defined()) p[2].copy_(dequantised_bias(layer.weights, p[0].size(0), in_scale));
        if (p[3].defined()) p[3].copy_(dequantised_bias(layer.recurrent, p[1].size(0), nn::kGruStateScale));
        break;
      default: break;
    }
  }
}

}  // namespace uno::train
