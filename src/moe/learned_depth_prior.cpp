#include "uno/learned_depth_prior.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "core/det_math.hpp"
#include "moe/model_impl.hpp"
#include "nn/graph_macs.hpp"
#include "nn/networks/depth_prior.hpp"
#include "nn/networks/frame_encoder.hpp"
#include "nn/networks/input_geometry.hpp"
#include "nn/networks/network_runner.hpp"

namespace uno {
namespace {

constexpr int kCodes = 256;  // every int8 output value

// depth(code) = 1 / (min + (max - min) sigmoid(dequantised code)), in
// det_exp: the table, and so every depth, has the same bits everywhere.
std::array<float, kCodes> depth_table(const nn::QuantParams& q) {
  using namespace nn::networks;
  std::array<float, kCodes> table{};
  for (int code = -128; code < 128; ++code) {
    const double out = static_cast<double>(nn::dequantize_value(static_cast<std::int8_t>(code), q));
    const double sigmoid = 1.0 / (1.0 + det_exp(-out));
    table[static_cast<std::size_t>(code + 128)] = static_cast<float>(
        1.0 / (kDepthPriorMinDisparity + (kDepthPriorMaxDisparity - kDepthPriorMinDisparity) * sigmoid));
  }
  return table;
}

}  // namespace

struct LearnedDepthPrior::Impl {
  nn::NetworkRunner runner;
  nn::networks::InputGeometry geometry;
  int frame_width = 0, frame_height = 0;
  int out_width = 0, out_height = 0;
  std::array<float, kCodes> table{};
  std::vector<float> depth;  // out_height x out_width, the keyframe last loaded
  bool loaded = false;
  std::string model_name;
  std::int64_t macs = 0;

  // Output pixel coordinates of frame pixel u: an input pixel u' covers
  // frame px [f (u' + crop), f (u' + crop + 1)), an output pixel o input px
  // [2 o, 2 o + 2); centres at integers throughout.
  float to_output(float u_px, int crop) const {
    const float f = static_cast<float>(geometry.factor);
    const float input = (u_px - (f - 1.0f) * 0.5f) / f - static_cast<float>(crop);
    return (input - 0.5f) * 0.5f;
  }
};

LearnedDepthPrior::LearnedDepthPrior(std::unique_ptr<Impl> impl) : impl_(std::move(impl)) {}
LearnedDepthPrior::~LearnedDepthPrior() = default;

Result<std::unique_ptr<LearnedDepthPrior>> LearnedDepthPrior::create(const Model& model, int frame_width,
                                                                     int frame_height) {
  const nn::ModelBundle& bundle = model.impl().bundle;
  const auto slot = static_cast<std::int32_t>(nn::BundleSlot::kDepth);
  const std::string where = "--depth-prior learned: model " + model.impl().name;
  if (!bundle.has(slot)) return usage_error(where + " has no depth network");
  auto impl = std::make_unique<Impl>();
  impl->geometry = nn::networks::choose_input_geometry(frame_width, frame_height, nn::networks::kDepthTargetPixels,
                                                       nn::networks::kDepthInputMultiple);
  if (!impl->geometry.valid()) return usage_error(where + ": frame too small for the depth network");
  const nn::NetworkValues values = bundle.values(slot);
  if (!(values.inputs[0] == nn::kImageInputQuant)) {
    return usage_error(where + ": depth image input is not at scale 1/255, zero point -128");
  }
  const auto spec = nn::networks::depth_prior_spec(impl->geometry.height, impl->geometry.width);
  if (const nn::Status s = impl->runner.configure(spec, values); !s.ok()) return usage_error(where + ": " + s.what);
  impl->frame_width = frame_width;
  impl->frame_height = frame_height;
  impl->out_width = impl->geometry.width / 2;
  impl->out_height = impl->geometry.height / 2;
  impl->table = depth_table(impl->runner.output_desc(0).quant);
  impl->depth.assign(static_cast<std::size_t>(impl->out_width) * static_cast<std::size_t>(impl->out_height), 0.0f);
  impl->model_name = model.impl().name;
  impl->macs = nn::graph_macs(impl->runner.graph());
  return std::unique_ptr<LearnedDepthPrior>(new LearnedDepthPrior(std::move(impl)));
}

Status LearnedDepthPrior::load(const Frame& frame) {
  Impl& m = *impl_;
  m.loaded = false;
  if (frame.image.width != m.frame_width || frame.image.height != m.frame_height) {
    return usage_error("learned depth prior: frame " + std::to_string(frame.index) + " differs from the camera's size");
  }
  nn::area_downsample(frame.image, m.geometry, m.runner.input(0));
  if (const nn::Status s = m.runner.invoke(); !s.ok()) {
    return runtime_error(std::string("learned depth prior: ") + s.what);
  }
  const std::span<const std::int8_t> out = m.runner.output(0);
  std::transform(out.begin(), out.end(), m.depth.begin(),
                 [&](std::int8_t q) { return m.table[static_cast<std::size_t>(static_cast<int>(q) + 128)]; });
  m.loaded = true;
  return ok_status();
}

std::optional<float> LearnedDepthPrior::depth_at(float u_px, float v_px) const {
  const Impl& m = *impl_;
  if (!m.loaded) return std::nullopt;
  const float x = m.to_output(u_px, m.geometry.crop_x);
  const float y = m.to_output(v_px, m.geometry.crop_y);
  // Half an output pixel beyond the centres still lies on the map (the
  // crop's margin does not: nothing there was seen).
  if (!(x >= -0.5f && y >= -0.5f && x <= static_cast<float>(m.out_width) - 0.5f &&
        y <= static_cast<float>(m.out_height) - 0.5f)) {
    return std::nullopt;
  }
  const float cx = std::clamp(x, 0.0f, static_cast<float>(m.out_width - 1));
  const float cy = std::clamp(y, 0.0f, static_cast<float>(m.out_height - 1));
  const int x0 = std::min(static_cast<int>(cx), m.out_width - 2 < 0 ? 0 : m.out_width - 2);
  const int y0 = std::min(static_cast<int>(cy), m.out_height - 2 < 0 ? 0 : m.out_height - 2);
  const int x1 = std::min(x0 + 1, m.out_width - 1), y1 = std::min(y0 + 1, m.out_height - 1);
  const float ax = cx - static_cast<float>(x0), ay = cy - static_cast<float>(y0);
  const auto at = [&](int xi, int yi) { return m.depth[static_cast<std::size_t>(yi * m.out_width + xi)]; };
  const float top = at(x0, y0) + ax * (at(x1, y0) - at(x0, y0));
  const float bottom = at(x0, y1) + ax * (at(x1, y1) - at(x0, y1));
  return top + ay * (bottom - top);
}

std::string LearnedDepthPrior::describe() const {
  const Impl& m = *impl_;
  return "learned (" + m.model_name + ": int8 depth network on " + std::to_string(m.geometry.width) + "x" +
         std::to_string(m.geometry.height) + ", " + std::to_string(m.macs / 1000000) + " M MACs per keyframe)";
}

}  // namespace uno
