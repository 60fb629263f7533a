// ImagePyramid: u8 image pyramid for coarse-to-fine tracking, storage
// allocated once by configure(); build() never allocates.
//
// Downsampling is the 5-tap binomial [1 4 6 4 1]/16 in x and y followed by
// taking every second sample (OpenCV's pyrDown kernel), in integer
// arithmetic with one rounding at the end. Why binomial and not a 2x2 box:
//  - the box average of pixels 2i and 2i+1 is centred at 2i + 0.5, so level
//    coordinates would need a half-pixel correction at every level; the
//    binomial kernel is centred on pixel 2i, so u_l = u_0 / 2^l exactly;
//  - the box kernel aliases high frequencies into the coarse levels, where
//    KLT looks for large motions; the binomial response is much cleaner.
// Borders replicate the edge pixel. Level l+1 is ((w_l + 1) / 2) x
// ((h_l + 1) / 2), as in OpenCV.
//
// Every level is stored with kPyramidBorderPx replicated pixels on each
// side: level(l) views the interior (stride_bytes > width), and reads up
// to kPyramidBorderPx outside it are valid and return the nearest edge
// pixel. Tracking patches that overhang the image thus need no clamping.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "frontend/frontend_types.hpp"
#include "uno/image_view.hpp"
#include "uno/result.hpp"

namespace uno {

// Coarsest level must stay large enough to hold a tracking patch.
constexpr int kMinPyramidLevelSidePx = 8;
// Replicated border around every level (>= the largest KLT patch radius
// plus its gradient and bilinear taps).
constexpr int kPyramidBorderPx = 32;

// The smallest image side whose `levels` levels all keep kMinPyramidLevelSidePx.
int min_pyramid_image_side_px(int levels);

class ImagePyramid {
 public:
  // Allocates all levels; fails (kUsage) for sizes above kMaxImageWidth x
  // kMaxImageHeight, levels outside [1, kMaxPyramidLevels], or a coarsest
  // level smaller than kMinPyramidLevelSidePx.
  Status configure(int width, int height, int levels);

  // Fills every level from `image`, whose size must be the configured one
  // (anything else is a programming error and aborts). No allocation;
  // level 0 is a copy, so the caller may reuse its buffer afterwards.
  void build(const ImageView& image);

  int levels() const { return levels_; }
  int width() const { return levels_ > 0 ? views_[0].width : 0; }
  int height() const { return levels_ > 0 ? views_[0].height : 0; }
  // Valid after build(); contents are undefined before the first build().
  ImageView level(int l) const { return views_[static_cast<std::size_t>(l)]; }

 private:
  // Fills level dst_level from level dst_level - 1 (whose border is set).
  void downsample(int dst_level);
  // Replicates the edge pixels of level l into its border.
  void fill_border(int l);
  std::uint8_t* interior(int l) { return storage_[static_cast<std::size_t>(l)].data() + interior_offset(l); }
  std::size_t interior_offset(int l) const {
    return static_cast<std::size_t>(kPyramidBorderPx) * static_cast<std::size_t>(views_[static_cast<std::size_t>(l)].stride_bytes) +
           kPyramidBorderPx;
  }

  int levels_ = 0;
  std::array<std::vector<std::uint8_t>, kMaxPyramidLevels> storage_;
  std::array<ImageView, kMaxPyramidLevels> views_{};
  // One row of vertically filtered sums (<= 16 * 255, fits u16) with two
  // samples beyond each end, so the horizontal pass has no branches.
  std::vector<std::uint16_t> row_sums_;
};

}  // namespace uno
