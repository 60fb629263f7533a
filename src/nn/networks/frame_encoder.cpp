#include "nn/networks/frame_encoder.hpp"

#include <algorithm>

#include "nn/networks/encoder.hpp"

namespace uno::nn {

void area_downsample(const ImageView& frame, const networks::InputGeometry& g, std::span<std::int8_t> out) {
  const std::int32_t f = g.factor;
  const std::int32_t n = f * f;
  for (std::int32_t y = 0; y < g.height; ++y) {
    const std::int32_t fy = (y + g.crop_y) * f;
    for (std::int32_t x = 0; x < g.width; ++x) {
      const std::int32_t fx = (x + g.crop_x) * f;
      std::int32_t sum = 0;
      for (std::int32_t dy = 0; dy < f; ++dy) {
        const std::uint8_t* row = frame.row(fy + dy) + fx;
        for (std::int32_t dx = 0; dx < f; ++dx) sum += row[dx];
      }
      out[static_cast<std::size_t>(y * g.width + x)] = static_cast<std::int8_t>((sum + n / 2) / n - 128);
    }
  }
}

Status FrameEncoder::configure(const NetworkValues& encoder, std::int32_t frame_width, std::int32_t frame_height) {
  geometry_ = networks::choose_input_geometry(frame_width, frame_height, networks::kEncoderTargetPixels,
                                              networks::kEncoderInputMultiple);
  if (!geometry_.valid()) return fail(ErrorKind::kBadShape, "frame too small for the encoder");
  if (!(encoder.inputs[networks::kEncoderImageInput] == kImageInputQuant)) {
    return fail(ErrorKind::kBadQuant, "encoder image input is not at scale 1/255, zero point -128");
  }
  UNO_NN_TRY(runner_.configure(networks::encoder_spec(geometry_.height, geometry_.width), encoder));
  frame_width_ = frame_width;
  frame_height_ = frame_height;
  state_.assign(static_cast<std::size_t>(networks::kGruUnits), 0);
  return ok_status();
}

Status FrameEncoder::encode(const ImageView& frame) {
  if (!runner_.configured()) return fail(ErrorKind::kNotConfigured, "FrameEncoder::encode before configure");
  if (frame.empty() || frame.width != frame_width_ || frame.height != frame_height_) {
    return fail(ErrorKind::kBadShape, "frame size differs from the configured one");
  }
  area_downsample(frame, geometry_, runner_.input(networks::kEncoderImageInput));
  std::ranges::copy(state_, runner_.input(networks::kEncoderStateInput).begin());
  UNO_NN_TRY(runner_.invoke());
  std::ranges::copy(runner_.output(networks::kEncoderStateOutput), state_.begin());
  return ok_status();
}

void FrameEncoder::reset() { std::ranges::fill(state_, std::int8_t{0}); }

std::span<const std::int8_t> FrameEncoder::features() const { return runner_.output(networks::kEncoderFeatureOutput); }

std::span<const std::int8_t> FrameEncoder::descriptor() const {
  return runner_.output(networks::kEncoderDescriptorOutput);
}

const TensorDesc& FrameEncoder::features_desc() const { return runner_.output_desc(networks::kEncoderFeatureOutput); }

const TensorDesc& FrameEncoder::descriptor_desc() const {
  return runner_.output_desc(networks::kEncoderDescriptorOutput);
}

}  // namespace uno::nn
