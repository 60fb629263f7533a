// Image: an owning 8-bit grey image whose storage is allocated once.
//
// reserve() allocates for a capacity; resize() within that capacity never
// allocates, so per-frame decoding into an Image is allocation-free after
// the first frame of a sequence.
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "uno/image_view.hpp"

namespace uno {

class Image {
 public:
  Image() = default;
  Image(int width, int height) { resize(width, height); }

  void reserve(std::size_t pixels) { pixels_.reserve(pixels); }
  void resize(int width, int height) {
    width_ = width;
    height_ = height;
    pixels_.resize(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  }

  // Deep copy of a view (e.g. to keep a frame past its source's next()).
  // Allocates only when the size grows.
  void assign(const ImageView& view) {
    resize(view.width, view.height);
    for (int y = 0; y < view.height; ++y) std::memcpy(row(y), view.row(y), static_cast<std::size_t>(view.width));
  }

  int width() const { return width_; }
  int height() const { return height_; }
  std::uint8_t* data() { return pixels_.data(); }
  const std::uint8_t* data() const { return pixels_.data(); }
  std::uint8_t* row(int y) { return pixels_.data() + static_cast<std::size_t>(y) * width_; }
  std::uint8_t& at(int x, int y) { return row(y)[x]; }
  std::uint8_t at(int x, int y) const { return pixels_[static_cast<std::size_t>(y) * width_ + x]; }

  ImageView view() const { return {pixels_.data(), width_, height_, width_}; }

 private:
  int width_ = 0;
  int height_ = 0;
  std::vector<std::uint8_t> pixels_;
};

}  // namespace uno
