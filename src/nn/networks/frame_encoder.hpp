// FrameEncoder: per frame, the u8 grey frame -> the encoder's int8 input
// (integer area averaging over factor x factor blocks and a centred crop,
// input_geometry.hpp; deterministic), the encoder, and the GRU state carried
// to the next frame. Buffers are sized in configure(); encode() allocates
// nothing.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "nn/networks/input_geometry.hpp"
#include "nn/networks/network_runner.hpp"
#include "uno/image_view.hpp"

namespace uno::nn {

// The encoder's (and the depth prior's) image input: real = pixel / 255,
// so q = pixel - 128. Fixed, so that the downsampling is integer only.
inline constexpr QuantParams kImageInputQuant{1.0f / 255.0f, -128};

class FrameEncoder {
 public:
  // encoder: the encoder's weights and quantisation (its image input must be at kImageInputQuant).
  Status configure(const NetworkValues& encoder, std::int32_t frame_width, std::int32_t frame_height);
  // frame must have the configured size. Updates features, descriptor and state.
  Status encode(const ImageView& frame);
  // Forgets the past: the next frame starts from H = 0.
  void reset();

  const networks::InputGeometry& geometry() const { return geometry_; }
  std::span<const std::int8_t> features() const;
  std::span<const std::int8_t> descriptor() const;
  std::span<const std::int8_t> state() const { return state_; }
  const TensorDesc& features_desc() const;
  const TensorDesc& descriptor_desc() const;

 private:
  void downsample(const ImageView& frame, std::span<std::int8_t> out) const;

  NetworkRunner runner_;
  networks::InputGeometry geometry_;
  std::int32_t frame_width_ = 0;
  std::int32_t frame_height_ = 0;
  std::vector<std::int8_t> state_;  // H_{t-1}; the graph's own input may be overwritten while it runs
};

// Integer area average of frame over factor x factor blocks from (crop_x,
// crop_y) in downsampled px, to `out` (g.height x g.width) as pixel - 128.
void area_downsample(const ImageView& frame, const networks::InputGeometry& g, std::span<std::int8_t> out);

}  // namespace uno::nn
