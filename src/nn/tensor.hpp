// Tensors of the engine: batch-1 NHWC maps (a vector is 1 x 1 x C) of int8
// values with affine quantisation real = scale * (q - zero_point).
#pragma once

#include <cstddef>
#include <cstdint>

namespace uno::nn {

// Bounds that keep every size computation far inside int64 and an arena
// allocation sane, whatever a model file says.
inline constexpr std::int32_t kMaxExtent = 1 << 16;
inline constexpr std::int64_t kMaxTensorElements = std::int64_t{1} << 26;

struct Shape {
  std::int32_t h = 1;
  std::int32_t w = 1;
  std::int32_t c = 1;

  std::int64_t elements() const { return static_cast<std::int64_t>(h) * w * c; }
  bool valid() const {
    return h > 0 && w > 0 && c > 0 && h <= kMaxExtent && w <= kMaxExtent && c <= kMaxExtent &&
           elements() <= kMaxTensorElements;
  }
  bool operator==(const Shape&) const = default;
};

// Activations: asymmetric int8 (any zero point in [-128, 127]).
struct QuantParams {
  float scale = 1.0f;
  std::int32_t zero_point = 0;

  bool operator==(const QuantParams&) const = default;
};

bool valid_quant(const QuantParams& q);

// Views the kernels take. Data is row-major h, w, c; no strides, no padding.
struct Int8In {
  const std::int8_t* data = nullptr;
  Shape shape;
  std::int32_t zero_point = 0;
};

struct Int8Out {
  std::int8_t* data = nullptr;
  Shape shape;
};

struct FloatIn {
  const float* data = nullptr;
  Shape shape;
};

struct FloatOut {
  float* data = nullptr;
  Shape shape;
};

inline std::size_t offset_hwc(const Shape& s, std::int32_t y, std::int32_t x) {
  return (static_cast<std::size_t>(y) * static_cast<std::size_t>(s.w) + static_cast<std::size_t>(x)) *
         static_cast<std::size_t>(s.c);
}

}  // namespace uno::nn
