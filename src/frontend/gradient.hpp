// Image gradients in s16 with the 3x3 Scharr operator.
//
// Why Scharr for whole-image gradients (corner scores): its [3 10 3]
// smoothing makes the gradient direction nearly isotropic, so the structure
// tensor of a rotated corner barely changes, which keeps corner scores and
// positions stable under camera roll. Central differences would alias
// more. (The KLT tracker differentiates its interpolated patches with
// central differences instead; see klt_tracker.hpp.)
//
// Scale: on a linear ramp I(x) = s * x the operator returns 32 * s, so
// gx, gy = kScharrGain * dI/dx, dI/dy, in [-4080, 4080] for u8 input.
// Signs: gx > 0 where brightness grows to the right, gy > 0 where it grows
// downwards.
#pragma once

#include <cstdint>
#include <vector>

#include "uno/image_view.hpp"
#include "uno/result.hpp"

namespace uno {

constexpr int kScharrGain = 32;

// The Scharr operator at column x of `row` (the one definition shared by
// every caller; inline so that row loops vectorise).
struct ScharrGradient {
  std::int16_t gx, gy;
};
inline ScharrGradient scharr_at(const std::uint8_t* above, const std::uint8_t* row, const std::uint8_t* below,
                                int x) {
  constexpr int kOuter = 3;   // weights 3 10 3: sum 16, times the two-pixel
  constexpr int kCentre = 10;  // baseline of the difference = kScharrGain
  const int dx = kOuter * ((above[x + 1] - above[x - 1]) + (below[x + 1] - below[x - 1])) +
                 kCentre * (row[x + 1] - row[x - 1]);
  const int dy = kOuter * ((below[x - 1] - above[x - 1]) + (below[x + 1] - above[x + 1])) +
                 kCentre * (below[x] - above[x]);
  return {static_cast<std::int16_t>(dx), static_cast<std::int16_t>(dy)};
}

// Gradients of one row from the rows above and below it, for x in
// [1, width - 2]; gx[0], gx[width-1] (and gy) are set to 0 because the
// operator needs both neighbours.
void scharr_row(const std::uint8_t* above, const std::uint8_t* row, const std::uint8_t* below, int width,
                std::int16_t* gx, std::int16_t* gy);

// Whole-image gradients, storage allocated once by configure(). The
// one-pixel image border is 0.
class GradientImage {
 public:
  Status configure(int width, int height);
  // `image` must have the configured size (else aborts: programming error).
  void compute(const ImageView& image);

  int width() const { return width_; }
  int height() const { return height_; }
  std::int16_t gx(int x, int y) const { return gx_[index(x, y)]; }
  std::int16_t gy(int x, int y) const { return gy_[index(x, y)]; }
  const std::int16_t* gx_row(int y) const { return gx_.data() + index(0, y); }
  const std::int16_t* gy_row(int y) const { return gy_.data() + index(0, y); }

 private:
  std::size_t index(int x, int y) const {
    return static_cast<std::size_t>(y) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(x);
  }
  int width_ = 0;
  int height_ = 0;
  std::vector<std::int16_t> gx_;
  std::vector<std::int16_t> gy_;
};

}  // namespace uno
