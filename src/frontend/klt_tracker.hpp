// KltTracker: pyramidal Lucas-Kanade point tracking in fixed point.
//
// Method: inverse-compositional Lucas-Kanade for a translation plus a
// per-patch brightness offset (Baker & Matthews 2004). The template patch
// and its gradients are taken once per level from the image tracked FROM,
// so the 2x2 structure tensor and its inverse are computed once per level
// and each iteration only resamples the other image. The offset is
// eliminated exactly (Schur complement): gradients and residuals are used
// relative to their patch means, so a global brightness change between
// frames does not bias the track.
//
// Arithmetic (see fixed_point_patch.hpp for the Q formats):
//   position              Q7 (1/128 px) when pixels are read; float between
//                         iterations (per point, not per pixel);
//   template T, sample I  Q4 values, int16, bilinear with Q14 weights;
//   gradients g           central differences of the interpolated template,
//                         g = T(x+1) - T(x-1) = 32 * dI/dx, int16;
//   sums                  sum g g^T, sum g (I - T), sum g, sum I, sum T in
//                         int64 (partial sums of <= 64 products in int32);
//   the 2x2 solve         in double, once per iteration from exact int64
//                         sums: IEEE operations without contraction, so it
//                         is bit-identical on every target too.
// Central differences rather than Scharr on the patch: the template is
// already smoothed by bilinear interpolation and by the pyramid, and a
// two-tap difference keeps the patch border at one pixel. Patch rows are
// padded to 16 values (zeros in the sums) so every loop runs whole vectors.
//
// Coarse to fine: the guess is scaled to the coarsest level, refined there,
// doubled, refined on the next level, ... A level whose template is too
// weakly textured keeps the current estimate; on level 0 that is kLost.
//
// Image border: a point is kOutOfImage unless its whole level-0 patch lies
// inside the image, in prev and in cur (uv within [window_half,
// size - 1 - window_half]); replicated border pixels would bias it.
//
// Forward-backward check: the result is tracked back from cur to prev,
// starting from the result minus the guessed displacement (so the backward
// search gets the same prior as the forward one, never the answer). A round
// trip missing prev_uv by more than fb_threshold_px, or a backward track
// that fails, gives kFailedForwardBackward.
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "frontend/fixed_point_patch.hpp"
#include "frontend/frontend_types.hpp"
#include "frontend/image_pyramid.hpp"
#include "frontend/kernels/frontend_kernels.hpp"
#include "uno/result.hpp"

namespace uno {

enum class TrackStatus : std::uint8_t { kTracked, kLost, kOutOfImage, kFailedForwardBackward };
const char* to_string(TrackStatus status);

constexpr int kMinKltWindowHalf = 2;
constexpr int kMaxKltWindowHalf = 15;
constexpr int kMaxKltIterations = 100;
constexpr int kMaxKltPoints = 1 << 16;

struct KltParams {
  int window_half = 7;          // patch side 2 * window_half + 1 = 15 px on every level
  int max_iterations = 15;      // per level
  float epsilon_px = 0.01f;     // stop level 0 when the update is shorter; level l uses 2^l times it
  float fb_threshold_px = 0.5f; // forward-backward round-trip tolerance; <= 0 disables the check
  // Textureless threshold on the smaller eigenvalue of the mean (offset-
  // compensated) structure tensor of the template, in (grey level / px)^2.
  // OpenCV's default minEigThreshold of 1e-4 is 0.1 in these units.
  float min_eigen_grey2 = 0.25f;
  bool compensate_offset = true;  // estimate a per-patch brightness offset
};

// Per-point diagnostics of the last track() call.
struct KltPointInfo {
  float fb_error_px = 0.0f;      // round-trip miss (0 when not checked)
  float min_eigen_grey2 = 0.0f;  // level-0 template, forward track
  std::int32_t iterations = 0;   // forward, summed over levels
  bool converged = false;        // forward level 0 met epsilon_px within max_iterations
};

class KltTracker {
 public:
  // Allocates the per-point diagnostics (max_points) and the patch scratch
  // buffers; fails (kUsage) for parameters outside their documented ranges.
  Status configure(int max_points, const KltParams& params);

  // Tracks prev_uv (pixels of prev's level 0) into cur. cur_uv holds the
  // initial guess on entry and the result on exit (unchanged when the
  // status is kOutOfImage before any tracking). The three spans must have
  // the same size <= max_points, and both pyramids the same size and level
  // count (else aborts: programming error). No allocation.
  void track(const ImagePyramid& prev, const ImagePyramid& cur, std::span<const Vec2f> prev_uv,
             std::span<Vec2f> cur_uv, std::span<TrackStatus> status);

  const KltParams& params() const { return params_; }
  int max_points() const { return static_cast<int>(info_.size()); }
  // Diagnostics of the last track(), one per point.
  std::span<const KltPointInfo> info() const { return {info_.data(), last_count_}; }

 private:
  struct OneTrack {
    Vec2f uv_px;
    TrackStatus status;
    float min_eigen_grey2;
    std::int32_t iterations;
    bool converged;
  };
  struct LevelResult {
    bool textured = false;    // template passed the eigenvalue test
    bool left_image = false;  // the estimate ran out of the image
    bool converged = false;   // an update fell below the tolerance
    float min_eigen_grey2 = 0.0f;
    std::int32_t iterations = 0;
  };

  // Coarse to fine from level `top` down to 0.
  OneTrack track_point(const ImagePyramid& from, const ImagePyramid& to, const Vec2f& from_uv,
                       const Vec2f& guess_uv, int top);
  // Refines the displacement d (level pixels) of the template at from_uv
  // (level pixels) on one level.
  LevelResult refine_level(const ImageView& from, const ImageView& to, const Vec2f& from_uv, float epsilon_px,
                           Vec2f* d);
  // Samples the template around from_uv (level pixels) and its gradients,
  // sums and inverse tensor; false when too weakly textured.
  bool prepare_template(const ImageView& from, const Vec2f& from_uv, float* min_eigen_grey2);

  KltParams params_;
  const frontend_kernels::KernelSet* kernels_ = nullptr;  // the pixel kernels (chosen once)
  int side_ = 0;    // 2 * window_half + 1
  int stride_ = 0;  // padded_patch_cols(side_): row stride of the patch buffers
  int pixels_ = 0;  // side_^2, the patch
  int values_ = 0;  // side_ * stride_ rounded up to the dot-product chunk: the buffers
  int ext_stride_ = 0;  // side_ + 2
  std::vector<std::int16_t> template_ext_;  // (side + 2) x ext_stride, for the gradients
  // side x stride, padding columns 0 (the sample's hold image values).
  std::vector<std::int16_t> template_, grad_x_, grad_y_, sample_;
  std::vector<std::int16_t> mask_;          // 1 on the patch, 0 on the padding
  std::vector<std::int16_t> keep_columns_;  // one row: all ones on the patch, 0 on the padding
  // Per-level template quantities (see klt_tracker.cpp).
  FixedPointUv template_centre_{};
  std::int64_t sum_t_ = 0, sum_gx_ = 0, sum_gy_ = 0, sum_gx_t_ = 0, sum_gy_t_ = 0;
  double inv_h_xx_ = 0, inv_h_xy_ = 0, inv_h_yy_ = 0;
  std::vector<KltPointInfo> info_;
  std::size_t last_count_ = 0;
};

}  // namespace uno
