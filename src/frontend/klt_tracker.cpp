#include "frontend/klt_tracker.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <string>

namespace uno {
namespace {

static_assert(kMaxKltWindowHalf + 2 <= kPyramidBorderPx, "patches at the far margin must stay in the border");

using frontend_kernels::Dot3;
using frontend_kernels::kDotChunk;
// g = 32 * dI/dx (central difference of Q4 values), so sum g g^T is 1024
// times the tensor in (grey level / px)^2.
constexpr double kGradientScaleSq = 1024.0;
// Solution scale: dI = g / 32, residual = (I - T) / 16, so
// d = -(sum g g^T / 1024)^-1 sum g (I - T) / 512 = -2 (sum g g^T)^-1 sum g (I - T).
constexpr double kUpdateScale = 2.0;

bool inside_image(const Vec2f& uv_px, const ImageView& image, float margin_px) {
  // Written so that NaN fails.
  return uv_px.x() >= -margin_px && uv_px.y() >= -margin_px &&
         uv_px.x() <= static_cast<float>(image.width - 1) + margin_px &&
         uv_px.y() <= static_cast<float>(image.height - 1) + margin_px;
}

}  // namespace

const char* to_string(TrackStatus status) {
  switch (status) {
    case TrackStatus::kTracked: return "tracked";
    case TrackStatus::kLost: return "lost";
    case TrackStatus::kOutOfImage: return "out_of_image";
    case TrackStatus::kFailedForwardBackward: return "failed_forward_backward";
  }
  return "unknown";
}

Status KltTracker::configure(int max_points, const KltParams& params) {
  if (max_points < 1 || max_points > kMaxKltPoints) {
    return usage_error("KltTracker: max_points " + std::to_string(max_points) + " outside 1.." +
                       std::to_string(kMaxKltPoints));
  }
  if (params.window_half < kMinKltWindowHalf || params.window_half > kMaxKltWindowHalf) {
    return usage_error("KltTracker: window_half " + std::to_string(params.window_half) + " outside " +
                       std::to_string(kMinKltWindowHalf) + ".." + std::to_string(kMaxKltWindowHalf));
  }
  if (params.max_iterations < 1 || params.max_iterations > kMaxKltIterations) {
    return usage_error("KltTracker: max_iterations " + std::to_string(params.max_iterations) + " outside 1.." +
                       std::to_string(kMaxKltIterations));
  }
  if (!(params.epsilon_px > 0.0f) || !(params.min_eigen_grey2 >= 0.0f) || std::isnan(params.fb_threshold_px)) {
    return usage_error("KltTracker: epsilon_px must be > 0, min_eigen_grey2 >= 0, fb_threshold_px a number");
  }
  params_ = params;
  kernels_ = &frontend_kernels::active();
  side_ = 2 * params.window_half + 1;
  stride_ = padded_patch_cols(side_);
  pixels_ = side_ * side_;
  values_ = (side_ * stride_ + kDotChunk - 1) / kDotChunk * kDotChunk;
  const auto values = static_cast<std::size_t>(values_);
  ext_stride_ = side_ + 2;
  // Slack of one padded row: the gradient loop runs whole padded rows.
  template_ext_.assign(static_cast<std::size_t>((side_ + 2) * ext_stride_ + stride_), 0);
  // Padding columns stay 0 in the template, its gradients and the mask, so
  // whole-buffer dot products see only the side x side patch.
  for (auto* v : {&template_, &grad_x_, &grad_y_, &sample_, &mask_}) v->assign(values, 0);
  for (int row = 0; row < side_; ++row)
    std::fill_n(mask_.begin() + static_cast<std::ptrdiff_t>(row * stride_), side_, std::int16_t{1});
  keep_columns_.assign(static_cast<std::size_t>(stride_), 0);
  std::fill_n(keep_columns_.begin(), side_, std::int16_t{-1});
  info_.assign(static_cast<std::size_t>(max_points), KltPointInfo{});
  last_count_ = 0;
  return ok_status();
}

void KltTracker::track(const ImagePyramid& prev, const ImagePyramid& cur, std::span<const Vec2f> prev_uv,
                       std::span<Vec2f> cur_uv, std::span<TrackStatus> status) {
  const std::size_t n = prev_uv.size();
  if (side_ == 0 || cur_uv.size() != n || status.size() != n || n > info_.size() || prev.levels() == 0 ||
      prev.levels() != cur.levels() || prev.width() != cur.width() || prev.height() != cur.height()) {
    std::abort();
  }
  const bool check_fb = params_.fb_threshold_px > 0.0f;
  for (std::size_t i = 0; i < n; ++i) {
    const Vec2f guess_uv = cur_uv[i];
    const OneTrack forward = track_point(prev, cur, prev_uv[i], guess_uv, prev.levels() - 1);
    KltPointInfo& info = info_[i];
    info = KltPointInfo{0.0f, forward.min_eigen_grey2, forward.iterations, forward.converged};
    cur_uv[i] = forward.uv_px;
    status[i] = forward.status;
    if (forward.status != TrackStatus::kTracked || !check_fb) continue;

    const Vec2f back_guess = forward.uv_px - (guess_uv - prev_uv[i]);
    const OneTrack backward = track_point(cur, prev, forward.uv_px, back_guess, prev.levels() - 1);
    info.fb_error_px = (backward.uv_px - prev_uv[i]).norm();
    if (backward.status != TrackStatus::kTracked || !(info.fb_error_px <= params_.fb_threshold_px)) {
      status[i] = TrackStatus::kFailedForwardBackward;
    }
  }
  last_count_ = n;
}

KltTracker::OneTrack KltTracker::track_point(const ImagePyramid& from, const ImagePyramid& to, const Vec2f& from_uv,
                                             const Vec2f& guess_uv, int top) {
  OneTrack result{guess_uv, TrackStatus::kOutOfImage, 0.0f, 0, false};
  // On level 0 the whole patch must be inside the image: replicated border
  // pixels would bias the track (coarser levels tolerate them).
  const float patch_margin_px = -static_cast<float>(params_.window_half);
  if (!inside_image(from_uv, from.level(0), patch_margin_px)) return result;

  // Powers of two: the level scalings are exact in float.
  Vec2f d = (guess_uv - from_uv) * std::ldexp(1.0f, -top);
  for (int l = top; l >= 0; --l) {
    if (l < top) d *= 2.0f;
    // Coarse levels only feed the next level's initial guess: their
    // tolerance grows with the level, which saves iterations there.
    const float epsilon_px = params_.epsilon_px * std::ldexp(1.0f, l);
    const LevelResult level = refine_level(from.level(l), to.level(l), from_uv * std::ldexp(1.0f, -l), epsilon_px, &d);
    result.iterations += level.iterations;
    if (level.left_image) {
      result.uv_px = from_uv + d * std::ldexp(1.0f, l);
      return result;
    }
    if (l == 0) {
      result.min_eigen_grey2 = level.min_eigen_grey2;
      result.converged = level.converged;
      if (!level.textured) {
        result.uv_px = from_uv + d;
        result.status = TrackStatus::kLost;
        return result;
      }
    }
  }
  result.uv_px = from_uv + d;
  result.status =
      inside_image(result.uv_px, to.level(0), patch_margin_px) ? TrackStatus::kTracked : TrackStatus::kOutOfImage;
  return result;
}

bool KltTracker::prepare_template(const ImageView& from, const Vec2f& from_uv, float* min_eigen_grey2) {
  template_centre_ = quantize_uv(from_uv);
  // One extra row/column on each side for the central differences.
  const std::int32_t ext_half_q7 = (params_.window_half + 1) * kSubpixelOne;
  kernels_->sample_patch(from, kPyramidBorderPx,
                         {template_centre_.u_q7 - ext_half_q7, template_centre_.v_q7 - ext_half_q7}, ext_stride_,
                         side_ + 2, template_ext_.data());
  kernels_->template_rows(template_ext_.data(), ext_stride_, keep_columns_.data(), side_, stride_, template_.data(),
                          grad_x_.data(), grad_y_.data());
  const std::int16_t* gx = grad_x_.data();
  const std::int16_t* gy = grad_y_.data();
  const std::int16_t* t = template_.data();
  const std::int16_t* ones = mask_.data();
  const Dot3 with_t = kernels_->dot3(gx, gy, ones, t, values_);
  const Dot3 with_gx = kernels_->dot3(gx, gy, ones, gx, values_);
  const Dot3 with_gy = kernels_->dot3(gy, ones, ones, gy, values_);
  sum_t_ = with_t.c;
  sum_gx_t_ = with_t.a;
  sum_gy_t_ = with_t.b;
  sum_gx_ = with_gx.c;
  sum_gy_ = with_gy.b;
  std::int64_t h_xx = with_gx.a;
  std::int64_t h_xy = with_gx.b;
  std::int64_t h_yy = with_gy.a;
  double norm = kGradientScaleSq * pixels_;
  if (params_.compensate_offset) {
    // Schur complement of the offset: N^2 times the covariance of g.
    const std::int64_t n = pixels_;
    h_xx = n * h_xx - sum_gx_ * sum_gx_;
    h_xy = n * h_xy - sum_gx_ * sum_gy_;
    h_yy = n * h_yy - sum_gy_ * sum_gy_;
    norm *= pixels_;
  }
  // Exact int64 -> double (all below 2^53); the rest is per point, not per pixel.
  const auto a = static_cast<double>(h_xx);
  const auto b = static_cast<double>(h_xy);
  const auto c = static_cast<double>(h_yy);
  const double half_diff = 0.5 * (a - c);
  const double lambda_min = 0.5 * (a + c) - std::sqrt(half_diff * half_diff + b * b);
  *min_eigen_grey2 = static_cast<float>(lambda_min / norm);
  if (!(*min_eigen_grey2 >= params_.min_eigen_grey2) || lambda_min <= 0.0) return false;
  const double det = a * c - b * b;
  if (!(det > 0.0)) return false;
  inv_h_xx_ = c / det;
  inv_h_xy_ = -b / det;
  inv_h_yy_ = a / det;
  return true;
}

KltTracker::LevelResult KltTracker::refine_level(const ImageView& from, const ImageView& to, const Vec2f& from_uv,
                                                 float epsilon_px, Vec2f* d) {
  LevelResult result;
  result.textured = prepare_template(from, from_uv, &result.min_eigen_grey2);
  if (!result.textured) return result;
  // Beyond this the patch holds only replicated border pixels.
  const auto far_margin_px = static_cast<float>(params_.window_half + 1);
  const Vec2f centre = dequantize_uv(template_centre_);
  const std::int64_t n = pixels_;
  const std::int32_t half_q7 = params_.window_half * kSubpixelOne;
  const float eps_sq = epsilon_px * epsilon_px;
  while (result.iterations < params_.max_iterations) {
    const Vec2f at = centre + *d;
    if (!inside_image(at, to, far_margin_px)) {
      result.left_image = true;
      return result;
    }
    const FixedPointUv at_q7 = quantize_uv(at);
    kernels_->sample_patch(to, kPyramidBorderPx, {at_q7.u_q7 - half_q7, at_q7.v_q7 - half_q7}, stride_, side_,
                           sample_.data());
    const Dot3 with_sample = kernels_->dot3(grad_x_.data(), grad_y_.data(), mask_.data(), sample_.data(), values_);
    std::int64_t b_x = with_sample.a - sum_gx_t_;
    std::int64_t b_y = with_sample.b - sum_gy_t_;
    if (params_.compensate_offset) {
      const std::int64_t offset_sum = with_sample.c - sum_t_;
      b_x = n * b_x - sum_gx_ * offset_sum;
      b_y = n * b_y - sum_gy_ * offset_sum;
    }
    const auto bx = static_cast<double>(b_x);
    const auto by = static_cast<double>(b_y);
    const Vec2f step(static_cast<float>(-kUpdateScale * (inv_h_xx_ * bx + inv_h_xy_ * by)),
                     static_cast<float>(-kUpdateScale * (inv_h_xy_ * bx + inv_h_yy_ * by)));
    *d += step;
    ++result.iterations;
    if (step.squaredNorm() < eps_sq) {
      result.converged = true;
      break;
    }
  }
  return result;
}

}  // namespace uno
