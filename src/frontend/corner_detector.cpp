#include "frontend/corner_detector.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <limits>
#include <string>

#include "frontend/integer_math.hpp"

namespace uno {
namespace {

constexpr int kWindowRows = 2 * kCornerWindowRadius + 1;
// Largest floor whose score still fits int32: lambda_min <= 255^2 anyway.
constexpr float kMaxScoreFloorGrey2 = 255.0f * 255.0f;

using WindowRows = std::array<const std::int32_t*, kWindowRows>;

// The 5x5 binomial sum at one column.
std::int32_t binomial_at(const WindowRows& r, int x) {
  constexpr std::array<std::int32_t, kWindowRows> kTaps = {1, 4, 6, 4, 1};
  std::int32_t total = 0;
  for (int k = 0; k < kWindowRows; ++k) {
    const std::int32_t* row = r[static_cast<std::size_t>(k)] + x - kCornerWindowRadius;
    total += kTaps[static_cast<std::size_t>(k)] *
             (row[0] + 4 * (row[1] + row[3]) + 6 * row[2] + row[4]);
  }
  return total;
}

std::int32_t segment_max(const std::int32_t* __restrict v, int begin, int end) {
  std::int32_t m = std::numeric_limits<std::int32_t>::min();
  for (int x = begin; x < end; ++x) m = std::max(m, v[x]);
  return m;
}

std::size_t pixel_index(int x, int y, int width) {
  return static_cast<std::size_t>(y) * static_cast<std::size_t>(width) + static_cast<std::size_t>(x);
}

}  // namespace

Status CornerDetector::configure(int width, int height, int cell_px, int border_px, const CornerParams& params) {
  const std::string size = std::to_string(width) + "x" + std::to_string(height);
  if (width <= 0 || height <= 0 || width > kMaxImageWidth || height > kMaxImageHeight) {
    return usage_error("CornerDetector: image size " + size + " outside 1x1.." + std::to_string(kMaxImageWidth) +
                       "x" + std::to_string(kMaxImageHeight));
  }
  if (cell_px < kMinCornerCellPx || cell_px > kMaxCornerCellPx) {
    return usage_error("CornerDetector: cell_px " + std::to_string(cell_px) + " outside " +
                       std::to_string(kMinCornerCellPx) + ".." + std::to_string(kMaxCornerCellPx));
  }
  if (border_px < kMinCornerBorderPx || 2 * border_px >= std::min(width, height)) {
    return usage_error("CornerDetector: border_px " + std::to_string(border_px) + " must be >= " +
                       std::to_string(kMinCornerBorderPx) + " and leave pixels inside a " + size + " image");
  }
  if (!(params.min_score_grey2 >= 0.0f && params.min_score_grey2 <= kMaxScoreFloorGrey2) ||
      !(params.min_distance_px >= 0.0f && params.min_distance_px <= static_cast<float>(kMaxImageWidth))) {
    return usage_error("CornerDetector: min_score_grey2 must be in [0, 65025] and min_distance_px in [0, 2048]");
  }
  kernels_ = &frontend_kernels::active();
  width_ = width;
  height_ = height;
  cell_px_ = cell_px;
  border_px_ = border_px;
  cells_x_ = (width + cell_px - 1) / cell_px;
  cells_y_ = (height + cell_px - 1) / cell_px;
  params_ = params;
  // A score must be strictly above the cell's running best, which starts
  // at min_score_ - 1: a floor of 0 still requires a positive eigenvalue.
  min_score_ = std::max<std::int32_t>(
      1, static_cast<std::int32_t>(std::lround(params.min_score_grey2 * static_cast<float>(kCornerScorePerGrey2))));

  const auto row = static_cast<std::size_t>(width);
  for (auto* ring : {&ring_xx_, &ring_xy_, &ring_yy_}) ring->assign(row * kWindowRows, 0);
  for (auto* v : {&col_xx_, &col_yy_, &sum_xx_, &sum_yy_, &bound_}) v->assign(row, 0);
  const auto cells = static_cast<std::size_t>(cells_x_) * static_cast<std::size_t>(cells_y_);
  cells_.assign(cells, CellBest{0, -1, -1});
  cell_blocked_.assign(cells, 0);
  candidates_.assign(cells, Corner{Vec2f::Zero(), 0});
  near_point_.assign(static_cast<std::size_t>(width) * static_cast<std::size_t>(height), 0);
  return ok_status();
}

int CornerDetector::detect(const ImageView& image, std::span<const Vec2f> existing_uv_px, std::span<Corner> out) {
  if (image.empty() || image.width != width_ || image.height != height_) std::abort();
  reset_cells(existing_uv_px);

  // Gradient rows needed for the structure windows of rows
  // [border, height - border - 1]; the ring holds the last kWindowRows.
  const int first_row = border_px_ - kCornerWindowRadius;
  const int last_row = height_ - 1 - border_px_ + kCornerWindowRadius;
  for (int g = first_row; g <= last_row; ++g) {
    const int pushed = g - first_row;
    const bool window_full = pushed >= kWindowRows - 1;
    push_gradient_row(image, g, pushed % kWindowRows, window_full);
    if (window_full) scan_row(g - kCornerWindowRadius, (pushed + 1) % kWindowRows);
  }
  return select(out);
}

void CornerDetector::reset_cells(std::span<const Vec2f> existing_uv_px) {
  std::fill(cells_.begin(), cells_.end(), CellBest{min_score_ - 1, -1, -1});
  std::fill(cell_blocked_.begin(), cell_blocked_.end(), std::uint8_t{0});
  std::memset(near_point_.data(), 0, near_point_.size());
  for (const Vec2f& uv : existing_uv_px) {
    if (!std::isfinite(uv.x()) || !std::isfinite(uv.y())) continue;
    // A point just outside the image still keeps new corners at a distance.
    stamp_disk(uv);
    if (uv.x() >= 0.0f && uv.y() >= 0.0f && uv.x() < static_cast<float>(width_) &&
        uv.y() < static_cast<float>(height_)) {
      const int cx = static_cast<int>(uv.x()) / cell_px_;
      const int cy = static_cast<int>(uv.y()) / cell_px_;
      cell_blocked_[static_cast<std::size_t>(cy * cells_x_ + cx)] = 1;
    }
  }
}

void CornerDetector::stamp_disk(const Vec2f& uv_px) {
  const float r = params_.min_distance_px;
  if (r <= 0.0f) return;
  // Also keeps the int conversions below in range.
  if (!(uv_px.x() >= -r && uv_px.y() >= -r && uv_px.x() <= static_cast<float>(width_ - 1) + r &&
        uv_px.y() <= static_cast<float>(height_ - 1) + r)) {
    return;
  }
  const int y0 = std::max(0, static_cast<int>(std::ceil(uv_px.y() - r)));
  const int y1 = std::min(height_ - 1, static_cast<int>(std::floor(uv_px.y() + r)));
  for (int y = y0; y <= y1; ++y) {
    const float dy = static_cast<float>(y) - uv_px.y();
    const float half_sq = r * r - dy * dy;
    if (half_sq < 0.0f) continue;
    const float half = std::sqrt(half_sq);
    const int x0 = std::max(0, static_cast<int>(std::ceil(uv_px.x() - half)));
    const int x1 = std::min(width_ - 1, static_cast<int>(std::floor(uv_px.x() + half)));
    if (x1 >= x0) std::memset(near_point_.data() + pixel_index(x0, y, width_), 1, static_cast<std::size_t>(x1 - x0 + 1));
  }
}

void CornerDetector::push_gradient_row(const ImageView& image, int y, int slot, bool window_full) {
  // Products are needed where the structure windows of the scored columns
  // reach: [border - 2, width - border + 2).
  const int begin = border_px_ - kCornerWindowRadius;
  const int end = width_ - border_px_ + kCornerWindowRadius;
  const auto row = static_cast<std::size_t>(width_);
  const auto ring_row = [&](std::vector<std::int32_t>& ring, int age) {
    return ring.data() + static_cast<std::size_t>((slot + kWindowRows - age) % kWindowRows) * row;
  };
  const std::uint8_t* above = image.row(y - 1);
  const std::uint8_t* centre = image.row(y);
  const std::uint8_t* below = image.row(y + 1);
  std::int32_t* xx = ring_row(ring_xx_, 0);
  std::int32_t* xy = ring_row(ring_xy_, 0);
  std::int32_t* yy = ring_row(ring_yy_, 0);
  if (!window_full) {
    kernels_->gradient_products(above, centre, below, begin, end, xx, xy, yy);
    return;
  }
  // The four older rows, oldest first: with this one they make the window
  // of row y - 2, whose vertical sums come out of the same pass.
  kernels_->gradient_products_and_vertical(above, centre, below, begin, end, xx, xy, yy, ring_row(ring_xx_, 4),
                                           ring_row(ring_xx_, 3), ring_row(ring_xx_, 2), ring_row(ring_xx_, 1),
                                           ring_row(ring_yy_, 4), ring_row(ring_yy_, 3), ring_row(ring_yy_, 2),
                                           ring_row(ring_yy_, 1), col_xx_.data(), col_yy_.data());
}

void CornerDetector::scan_row(int y, int oldest_slot) {
  const int x_begin = border_px_;
  const int x_end = width_ - border_px_;
  WindowRows xy;
  for (int k = 0; k < kWindowRows; ++k) {
    xy[static_cast<std::size_t>(k)] =
        ring_xy_.data() + static_cast<std::size_t>((oldest_slot + k) % kWindowRows) * static_cast<std::size_t>(width_);
  }
  // The vertical sums came with the newest products (push_gradient_row).
  // lambda_min <= min(a, c): a bound computed for the whole row in vector
  // code, so that most of a cell is rejected without the square root.
  kernels_->binomial_horizontal(col_xx_.data(), col_yy_.data(), x_begin, x_end, sum_xx_.data(), sum_yy_.data(),
                                bound_.data());
  const std::int32_t* sxx = sum_xx_.data();
  const std::int32_t* syy = sum_yy_.data();
  const std::int32_t* bound = bound_.data();

  const std::uint8_t* near_row = near_point_.data() + pixel_index(0, y, width_);
  const int cy = y / cell_px_;
  for (int cx = x_begin / cell_px_; cx <= (x_end - 1) / cell_px_; ++cx) {
    const auto cell = static_cast<std::size_t>(cy * cells_x_ + cx);
    if (cell_blocked_[cell] != 0) continue;
    CellBest& best = cells_[cell];
    const int x0 = std::max(cx * cell_px_, x_begin);
    const int x1 = std::min((cx + 1) * cell_px_, x_end);
    if (segment_max(bound, x0, x1) <= best.score) continue;
    for (int x = x0; x < x1; ++x) {
      if (bound[x] <= best.score) continue;
      // The off-diagonal sum is needed only here, so it is never formed
      // for the whole row.
      const std::int64_t sxy = binomial_at(xy, x);
      // lambda_min > s  <=>  (a - s)(c - s) > b^2 given a, c > s: exact and
      // without the square root, which only a new record needs. A score
      // above s implies lambda_min > s, so no record is lost.
      const std::int64_t s_best = best.score;
      if ((sxx[x] - s_best) * (syy[x] - s_best) <= sxy * sxy || near_row[x] != 0) continue;
      const auto score = static_cast<std::int32_t>(min_eigenvalue_2x2(sxx[x], sxy, syy[x]));
      if (score <= best.score) continue;
      best = CellBest{score, x, y};
    }
  }
}

int CornerDetector::select(std::span<Corner> out) {
  std::size_t n = 0;
  for (const CellBest& c : cells_) {
    if (c.x >= 0) candidates_[n++] = Corner{Vec2f(static_cast<float>(c.x), static_cast<float>(c.y)), c.score};
  }
  const auto end = candidates_.begin() + static_cast<std::ptrdiff_t>(n);
  std::sort(candidates_.begin(), end, [](const Corner& a, const Corner& b) {
    if (a.score != b.score) return a.score > b.score;
    if (a.uv_px.y() != b.uv_px.y()) return a.uv_px.y() < b.uv_px.y();
    return a.uv_px.x() < b.uv_px.x();
  });
  int count = 0;
  for (auto it = candidates_.begin(); it != end && count < static_cast<int>(out.size()); ++it) {
    const auto x = static_cast<int>(it->uv_px.x());
    const auto y = static_cast<int>(it->uv_px.y());
    if (near_point_[pixel_index(x, y, width_)] != 0) continue;
    out[static_cast<std::size_t>(count++)] = *it;
    stamp_disk(it->uv_px);
  }
  return count;
}

}  // namespace uno
