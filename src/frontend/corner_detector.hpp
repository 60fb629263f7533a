// CornerDetector: Shi-Tomasi corners on a grid, in integer arithmetic.
//
// Why Shi-Tomasi (minimum eigenvalue of the structure tensor) rather than
// FAST or Harris: KLT solves a 2x2 system with exactly that structure
// tensor, and Shi & Tomasi ("Good features to track", 1994) showed that its
// smaller eigenvalue is what makes a window trackable; FAST responds to
// segment-test patterns that need not be well conditioned for KLT, and the
// Harris response mixes both eigenvalues through an arbitrary k.
//
// Score: the structure tensor of Scharr gradients (g = 32 * grad I, see
// gradient.hpp) weighted by the 5x5 binomial window [1 4 6 4 1]^2 / 256,
// in int32; the smaller eigenvalue is computed exactly in int64 (integer
// square root). Hence
//   score = kCornerScorePerGrey2 * lambda_min(weighted mean of
//           grad I grad I^T), with grad I in grey levels per pixel.
// Why a binomial and not a box window: at an X-junction (checkerboard) or
// along a straight stretch next to a corner, every box position that
// covers the junction has the same tensor, a plateau of equal scores whose
// raster-first pixel sits 1.5 px off the vertex; the centre-weighted window
// peaks at the vertex.
//
// Selection: the image is split into cell_px x cell_px cells; each cell
// contributes its strongest pixel if the score reaches the absolute floor
// CornerParams::min_score_grey2 (a per-cell adaptive threshold: a
// low-texture cell still yields its best corner when it is above noise).
// Cells holding an existing tracked point are skipped, and no pixel within
// min_distance_px of an existing point is chosen. The cell winners are then
// visited by decreasing score and a winner closer than min_distance_px to a
// stronger accepted one is dropped (two cells sharing one corner).
//
// Determinism: inside a cell the first pixel in raster order wins a tie;
// the output is sorted by score, ties by row then column. Same image and
// existing points -> same corners in the same order, on every platform.
// Positions are integer pixel centres (KLT refines them).
#pragma once

#include <cstdint>
#include <span>
#include <vector>

#include "frontend/frontend_types.hpp"
#include "frontend/kernels/frontend_kernels.hpp"
#include "uno/image_view.hpp"
#include "uno/result.hpp"

namespace uno {

struct Corner {
  Vec2f uv_px;
  std::int32_t score;  // see kCornerScorePerGrey2
};

// Radius of the structure-tensor window (5x5).
constexpr int kCornerWindowRadius = 2;
// Gradient products are shifted right by this before the window sum, so
// that the weighted sum (weights total 256) of 4080^2 products fits int32.
constexpr int kCornerProductShift = 4;
// score / kCornerScorePerGrey2 = lambda_min in (grey level / px)^2:
// window weight 256 * Scharr gain 32^2 / 2^kCornerProductShift.
constexpr std::int32_t kCornerScorePerGrey2 = 256 * 32 * 32 >> kCornerProductShift;
// The window plus the 3x3 gradient operator must fit inside the image.
constexpr int kMinCornerBorderPx = kCornerWindowRadius + 1;
// The border the front-end detects inside: a corner's 15 x 15 tracking
// patch (KLT's and the affine refiner's, half 7) and the refiner's
// gradient ring stay in the image.
constexpr int kCornerBorderPx = 8;
constexpr int kMinCornerCellPx = 4;
constexpr int kMaxCornerCellPx = 512;

struct CornerParams {
  // Absolute floor on lambda_min, (grey level / px)^2. Sensor noise of
  // sigma grey levels gives flat regions lambda_min ~ 0.2 sigma^2, so 2
  // rejects noise up to sigma ~ 3 yet keeps the faint corners of low-texture
  // scenes (TartanAir corridors, EuRoC).
  float min_score_grey2 = 2.0f;
  // Minimum distance to existing points and between new corners.
  float min_distance_px = 8.0f;
};

class CornerDetector {
 public:
  // Allocates all buffers. border_px >= kMinCornerBorderPx keeps the
  // structure window inside the image; fails (kUsage) otherwise, or for
  // sizes above kMaxImageWidth x kMaxImageHeight.
  Status configure(int width, int height, int cell_px, int border_px, const CornerParams& params = {});

  // Writes up to out.size() corners, strongest first, and returns how many.
  // `image` must have the configured size (else aborts). No allocation.
  int detect(const ImageView& image, std::span<const Vec2f> existing_uv_px, std::span<Corner> out);

  int cells_x() const { return cells_x_; }
  int cells_y() const { return cells_y_; }
  const CornerParams& params() const { return params_; }

 private:
  struct CellBest {
    std::int32_t score;
    std::int32_t x;
    std::int32_t y;
  };

  void reset_cells(std::span<const Vec2f> existing_uv_px);
  void stamp_disk(const Vec2f& uv_px);
  // Gradient products of image row y into ring slot `slot`; once the ring
  // is full, also the vertical window sums of row y - 2.
  void push_gradient_row(const ImageView& image, int y, int slot, bool window_full);
  // Scores row y; oldest_slot holds the gradient products of row y - 2.
  void scan_row(int y, int oldest_slot);
  int select(std::span<Corner> out);

  const frontend_kernels::KernelSet* kernels_ = nullptr;  // the pixel kernels (chosen once)
  int width_ = 0;
  int height_ = 0;
  int cell_px_ = 0;
  int border_px_ = 0;
  int cells_x_ = 0;
  int cells_y_ = 0;
  CornerParams params_;
  std::int32_t min_score_ = 0;

  // Ring of the last 5 rows of gradient products; the diagonal ones
  // weighted vertically, then horizontally (the tensor of one row), and
  // min of the two: an upper bound of lambda_min.
  std::vector<std::int32_t> ring_xx_, ring_xy_, ring_yy_;
  std::vector<std::int32_t> col_xx_, col_yy_;
  std::vector<std::int32_t> sum_xx_, sum_yy_;
  std::vector<std::int32_t> bound_;
  std::vector<CellBest> cells_;
  std::vector<std::uint8_t> cell_blocked_;
  // Pixels within min_distance_px of an existing or accepted point.
  std::vector<std::uint8_t> near_point_;
  std::vector<Corner> candidates_;
};

}  // namespace uno
