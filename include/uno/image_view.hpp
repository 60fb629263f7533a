// ImageView: a non-owning view of an 8-bit grey image.
//
// Ownership: the view never owns pixels; whoever produced it (a frame slot,
// a decoder buffer, a capture driver's mmap buffer) keeps them alive for as
// long as the view is used. stride_bytes >= width allows padded rows and
// sub-images without copies.
#pragma once

#include <cstdint>

namespace uno {

struct ImageView {
  const std::uint8_t* data = nullptr;
  int width = 0;
  int height = 0;
  int stride_bytes = 0;

  bool empty() const { return data == nullptr || width <= 0 || height <= 0; }
  const std::uint8_t* row(int y) const { return data + static_cast<std::ptrdiff_t>(y) * stride_bytes; }
  std::uint8_t at(int x, int y) const { return row(y)[x]; }
};

}  // namespace uno
