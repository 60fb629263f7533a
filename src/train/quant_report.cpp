#include "train/quant_report.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

#include "nn/float_runner.hpp"
#include "nn/networks/depth_prior.hpp"
#include "nn/networks/encoder.hpp"
#include "nn/networks/expert_runner.hpp"
#include "nn/networks/network_runner.hpp"
#include "nn/networks/pose_expert.hpp"
#include "train/trainer_impl.hpp"

namespace uno::train {
namespace {

constexpr double kRadToDeg = 180.0 / M_PI;

// Item b of an NCHW tensor in the engine's h, w, c order.
std::vector<float> hwc_values(const torch::Tensor& t, std::int64_t b) {
  const auto x = t.detach()[b].permute({1, 2, 0}).contiguous().to(torch::kFloat32);
  return {x.data_ptr<float>(), x.data_ptr<float>() + x.numel()};
}

nn::Shape input_shape(const torch::Tensor& t) {
  return {static_cast<std::int32_t>(t.size(2)), static_cast<std::int32_t>(t.size(3)),
          static_cast<std::int32_t>(t.size(1))};
}

// The network up to layer `layer`, that layer's output its only output.
nn::NetworkSpec prefix_spec(const nn::NetworkSpec& full, std::int32_t layer) {
  nn::NetworkSpec s = full;
  s.layer_count = layer + 1;
  s.outputs[0] = full.input_count + layer;
  s.output_count = 1;
  return s;
}

const char* kind_name(nn::LayerKind kind) {
  switch (kind) {
    case nn::LayerKind::kConv2d: return "conv";
    case nn::LayerKind::kDepthwiseConv2d: return "depthwise";
    case nn::LayerKind::kLinear: return "linear";
    case nn::LayerKind::kMaxPool: return "max pool";
    case nn::LayerKind::kAveragePool: return "avg pool";
    case nn::LayerKind::kConcatenation: return "concat";
    case nn::LayerKind::kGru: return "gru";
    case nn::LayerKind::kCorrelation: return "correlation";
    case nn::LayerKind::kGlobalAveragePool: return "global avg";
    case nn::LayerKind::kUpsample2x: return "upsample";
    case nn::LayerKind::kGridPool: return "grid pool";
  }
  return "?";
}

void write_inputs(nn::NetworkRunner& runner, const std::vector<torch::Tensor>& call, std::int32_t inputs,
                  std::int64_t b) {
  for (std::int32_t i = 0; i < inputs; ++i) {
    const std::vector<float> v = hwc_values(call[static_cast<std::size_t>(i)], b);
    nn::quantize(v, runner.input_desc(i).quant, runner.input(i));
  }
}

void compare(const nn::NetworkRunner& runner, const std::vector<float>& ref, LayerError& e) {
  const auto q = runner.output(0);
  const nn::QuantParams p = runner.output_desc(0).quant;
  for (std::size_t k = 0; k < ref.size(); ++k) {
    const double d = nn::dequantize_value(q[k], p) - ref[k];
    e.diff_squares += d * d;
    e.ref_squares += static_cast<double>(ref[k]) * ref[k];
    e.max_steps = std::max(e.max_steps, std::abs(d) / p.scale);
  }
  e.values += static_cast<std::int64_t>(ref.size());
}

Eigen::Matrix3d rotation(const std::array<double, 3>& r) {
  const Eigen::Vector3d v(r[0], r[1], r[2]);
  const double angle = v.norm();
  if (angle == 0.0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, v / angle).toRotationMatrix();
}

Eigen::Vector3d translation(const nn::LearnedPose& p) {
  return std::exp(p.log_scale) * Eigen::Vector3d(p.translation_unit[0], p.translation_unit[1], p.translation_unit[2]);
}

// The float expert's 7 outputs as the runtime reads them (expert_runner.cpp's decode_pose).
nn::LearnedPose float_pose(const torch::Tensor& row) {
  const auto r = row.to(torch::kFloat64).contiguous();
  const double* v = r.data_ptr<double>();
  nn::LearnedPose p;
  const double norm = std::sqrt(v[3] * v[3] + v[4] * v[4] + v[5] * v[5]);
  for (std::size_t i = 0; i < 3; ++i) {
    p.rotation_rad[i] = nn::networks::pose_rotation_rad(v[nn::networks::kPoseRotation + i]);
    p.translation_unit[i] = norm > 0.0 ? v[nn::networks::kPoseTranslation + i] / norm : 0.0;
  }
  p.log_scale = nn::networks::pose_log_scale(v[nn::networks::kPoseLogScale]);
  return p;
}

void add_pose_error(const nn::LearnedPose& q, const nn::LearnedPose& f, ErrorStats& rotation_deg,
                    ErrorStats& translation_pct) {
  const Eigen::AngleAxisd d(rotation(q.rotation_rad).transpose() * rotation(f.rotation_rad));
  rotation_deg.add(std::abs(d.angle()) * kRadToDeg);
  const Eigen::Vector3d tf = translation(f);
  translation_pct.add(100.0 * (translation(q) - tf).norm() / std::max(tf.norm(), 1e-12));
}

double depth_of(double raw) { return 1.0 / (kMinDisparity + (kMaxDisparity - kMinDisparity) / (1.0 + std::exp(-raw))); }

torch::Tensor frames(const std::vector<float>& data, std::int64_t n, std::int64_t h, std::int64_t w) {
  return torch::from_blob(const_cast<float*>(data.data()), {n, 1, h, w}).clone();
}

}  // namespace

void ErrorStats::add(double v) {
  sum += v;
  max = std::max(max, v);
  ++count;
  values.push_back(v);
}

double ErrorStats::p95() const {
  if (values.empty()) return 0.0;
  std::vector<double> v = values;
  const auto k = static_cast<std::size_t>(std::llround(0.95 * static_cast<double>(v.size() - 1)));
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

double LayerError::relative_rms() const { return ref_squares > 0.0 ? std::sqrt(diff_squares / ref_squares) : 0.0; }

nn::Status LayerErrorMeter::add(const nn::NetworkSpec& spec, const std::vector<torch::Tensor>& call,
                                std::int64_t max_items) {
  const std::int32_t slot = nn::bundle_slot(spec.name);
  if (slot < 0 || !model_.has(slot)) return nn::fail(nn::ErrorKind::kBadParams, "network missing from the model");
  const nn::NetworkValues values = model_.values(slot);
  const nn::NetworkSpec full = nn::bundle_spec(slot, model_.learned_experts(), input_shape(call[0]));
  auto& errors = errors_[spec.name];
  if (errors.empty()) order_.push_back(spec.name);
  errors.resize(static_cast<std::size_t>(full.layer_count));
  const std::int64_t items = std::min<std::int64_t>(call[0].size(0), max_items);
  for (std::int32_t i = 0; i < full.layer_count; ++i) {
    nn::NetworkRunner runner;
    UNO_NN_TRY(runner.configure(prefix_spec(full, i), values));
    for (std::int64_t b = 0; b < items; ++b) {
      write_inputs(runner, call, full.input_count, b);
      UNO_NN_TRY(runner.invoke());
      compare(runner, hwc_values(call[static_cast<std::size_t>(full.input_count + i)], b),
              errors[static_cast<std::size_t>(i)]);
    }
  }
  return nn::ok_status();
}

void LayerErrorMeter::print(std::FILE* out) const {
  std::fprintf(out, "int8 vs float per layer (relative RMS error; largest error in quantisation steps):\n");
  for (const std::string& name : order_) {
    const std::int32_t slot = nn::bundle_slot(name);
    const nn::NetworkSpec spec = nn::bundle_spec(slot, model_.learned_experts(), model_.graph(slot).tensor(0).shape);
    const auto& errors = errors_.at(name);
    for (std::size_t i = 0; i < errors.size(); ++i) {
      const nn::SpecLayer& l = spec.layers[i];
      std::fprintf(out, "  %-8s %-14s %-11s %7.3f %%  %6.1f steps\n", name.c_str(), l.name, kind_name(l.kind),
                   100.0 * errors[i].relative_rms(), errors[i].max_steps);
    }
  }
}

void OutputErrors::print(std::FILE* out) const {
  std::fprintf(out, "int8 vs float per output (mean / 95th percentile / max):\n");
  for (const auto& [name, r] : rotation_deg) {
    const ErrorStats& t = translation_pct.at(name);
    std::fprintf(out, "  %-8s rotation %.4f / %.4f / %.4f deg, translation %.3f / %.3f / %.3f %% (%lld pairs)\n",
                 name.c_str(), r.mean(), r.p95(), r.max, t.mean(), t.p95(), t.max, static_cast<long long>(r.count));
  }
  if (depth_relative.count > 0) {
    std::fprintf(out, "  depth    relative depth error %.3f / %.3f / %.3f %% (%lld pixels)\n",
                 100.0 * depth_relative.mean(), 100.0 * depth_relative.p95(), 100.0 * depth_relative.max,
                 static_cast<long long>(depth_relative.count));
  }
}

namespace {

// The int8 encoder's features of every frame of `images` ([n, 1, h, w]), state 0.
nn::Status int8_features(const nn::ModelBundle& model, const torch::Tensor& images, nn::NetworkRunner& encoder,
                         std::vector<std::vector<std::int8_t>>& features) {
  const nn::Shape in = input_shape(images);
  const auto slot = static_cast<std::int32_t>(nn::BundleSlot::kEncoder);
  UNO_NN_TRY(encoder.configure(nn::networks::encoder_spec(in.h, in.w), model.values(slot)));
  for (std::int64_t f = 0; f < images.size(0); ++f) {
    nn::quantize(hwc_values(images, f), encoder.input_desc(nn::networks::kEncoderImageInput).quant,
                 encoder.input(nn::networks::kEncoderImageInput));
    std::ranges::fill(encoder.input(nn::networks::kEncoderStateInput), std::int8_t{0});
    UNO_NN_TRY(encoder.invoke());
    const auto out = encoder.output(nn::networks::kEncoderFeatureOutput);
    features.emplace_back(out.begin(), out.end());
  }
  return nn::ok_status();
}

// Pairs (t-1, t), (t, t+1) of every triplet through every learned expert.
nn::Status measure_poses(const nn::ModelBundle& model, FloatModules& modules, const torch::Tensor& images,
                         std::int64_t triplets, OutputErrors& errors) {
  torch::NoGradGuard no_grad;
  nn::NetworkRunner encoder;
  std::vector<std::vector<std::int8_t>> features;
  UNO_NN_TRY(int8_features(model, images, encoder, features));
  const std::int32_t experts = model.learned_experts();
  std::vector<nn::NetworkValues> values;
  for (std::int32_t k = 1; k <= experts; ++k) values.push_back(model.values(nn::expert_slot(k)));
  std::vector<const nn::NetworkValues*> pointers;
  for (const auto& v : values) pointers.push_back(&v);
  nn::LearnedExpertRunner runner;
  UNO_NN_TRY(runner.configure(model.values(static_cast<std::int32_t>(nn::BundleSlot::kPair)), pointers,
                              encoder.output_desc(nn::networks::kEncoderFeatureOutput)));
  const auto state = torch::zeros({images.size(0), nn::networks::kGruUnits, 1, 1});
  const auto f = modules.at("encoder")->forward({images, state})[nn::networks::kEncoderFeatureOutput];
  for (std::int64_t t = 0; t < triplets; ++t) {
    for (std::int64_t j = 0; j < 2; ++j) {
      const std::int64_t older = 3 * t + j;
      const auto volume = modules.at("pair")->forward({f.slice(0, older, older + 1), f.slice(0, older + 1, older + 2)});
      UNO_NN_TRY(
          runner.correlate(features[static_cast<std::size_t>(older)], features[static_cast<std::size_t>(older + 1)]));
      for (std::int32_t k = 1; k <= experts; ++k) {
        const std::string name = nn::networks::expert_name(k);
        nn::LearnedPose q;
        UNO_NN_TRY(runner.run(k, q));
        const auto row = modules.at(name)->forward({volume[0]})[0].reshape({-1});
        add_pose_error(q, float_pose(row), errors.rotation_deg[name], errors.translation_pct[name]);
      }
    }
  }
  return nn::ok_status();
}

nn::Status measure_depth(const nn::ModelBundle& model, FloatModules& modules, const torch::Tensor& images,
                         OutputErrors& errors) {
  torch::NoGradGuard no_grad;
  const nn::Shape in = input_shape(images);
  nn::NetworkRunner depth;
  UNO_NN_TRY(depth.configure(nn::networks::depth_prior_spec(in.h, in.w),
                             model.values(static_cast<std::int32_t>(nn::BundleSlot::kDepth))));
  const auto raw = modules.at("depth")->forward({images})[0];
  for (std::int64_t f = 0; f < images.size(0); ++f) {
    nn::quantize(hwc_values(images, f), depth.input_desc(0).quant, depth.input(0));
    UNO_NN_TRY(depth.invoke());
    const std::vector<float> ref = hwc_values(raw, f);
    const auto q = depth.output(0);
    for (std::size_t k = 0; k < ref.size(); ++k) {
      const double d_float = depth_of(ref[k]);
      const double d_int8 = depth_of(nn::dequantize_value(q[k], depth.output_desc(0).quant));
      errors.depth_relative.add(std::abs(d_int8 - d_float) / d_float);
    }
  }
  return nn::ok_status();
}

}  // namespace

nn::Status measure_outputs(const nn::ModelBundle& model, FloatModules& modules, const TripletBatch& batch,
                           OutputErrors& errors) {
  const std::int64_t n = static_cast<std::int64_t>(batch.size) * kTripletFrames;
  if (model.has(static_cast<std::int32_t>(nn::BundleSlot::kEncoder)) && model.learned_experts() > 0) {
    UNO_NN_TRY(measure_poses(model, modules, frames(batch.encoder_frames, n, batch.encoder_height, batch.encoder_width),
                             batch.size, errors));
  }
  if (model.has(static_cast<std::int32_t>(nn::BundleSlot::kDepth))) {
    UNO_NN_TRY(
        measure_depth(model, modules, frames(batch.depth_frames, n, batch.depth_height, batch.depth_width), errors));
  }
  return nn::ok_status();
}

}  // namespace uno::train
