// DepthFolderPrior: a DepthPrior read from a folder of per-frame depth maps,
// the n-th file in byte-wise file-name order belonging to frame n.
//
// Files: 16-bit grey PNG (*.png; prior = code * png_scale, codes 0 and
// 65535 = no depth, the convention of TUM RGB-D and ../shared/data's
// depth/ folders, which store millimetres) or raw little-endian float32
// (*.f32, *.raw: width * height values, row-major, no header; 0, negative
// and non-finite = no depth). Every map must have the image's size.
//
// Only keyframes are loaded (the odometry asks), so a depth map costs one
// decode per keyframe. The depth buffer and the PNG scratch are sized at
// open; load() makes no C++ heap allocation after that (libpng mallocs its
// own decoder state per file, as for every PNG frame of a dataset source).
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "uno/depth_prior.hpp"

namespace uno::io {

// ../shared/data's depth PNGs are millimetres; the default makes the prior
// metres. (The back-end fits scale and shift anyway: this only sets the
// numbers' magnitude.)
constexpr double kDefaultDepthPngScale = 0.001;

class DepthFolderPrior final : public DepthPrior {
 public:
  // Checks at open what can be checked without decoding every file: the
  // folder exists and holds depth maps, at least frame_count of them (when
  // known), and the first one has width x height. kInput errors name the
  // folder or the file.
  static Result<std::unique_ptr<DepthFolderPrior>> open(const std::filesystem::path& dir, int width, int height,
                                                        std::optional<std::uint64_t> frame_count,
                                                        double png_scale = kDefaultDepthPngScale);

  Status load(const Frame& frame) override;
  std::optional<float> depth_at(float u_px, float v_px) const override;
  std::string describe() const override;

  int map_count() const { return static_cast<int>(files_.size()); }

 private:
  DepthFolderPrior(std::filesystem::path dir, std::vector<std::string> files, int width, int height, double png_scale);
  Status load_png(const std::string& path);
  Status load_f32(const std::string& path);
  Status check_size(const std::string& path, int width, int height) const;

  std::filesystem::path dir_;
  std::vector<std::string> files_;
  std::vector<std::uint8_t> file_is_png_;  // per file, decided at open (no path parsing per frame)
  int width_ = 0;
  int height_ = 0;
  double png_scale_ = 1.0;
  std::vector<float> depth_;               // width * height, <= 0 where there is no depth
  std::vector<std::uint16_t> png_codes_;   // PNG decode scratch, width * height
  std::vector<std::uint8_t> f32_bytes_;    // raw read scratch, 4 * width * height
  bool loaded_ = false;
};

}  // namespace uno::io
