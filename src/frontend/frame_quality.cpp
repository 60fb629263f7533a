#include "frontend/frame_quality.hpp"

#include <algorithm>
#include <cstdlib>

namespace uno {
namespace {

constexpr int kFineLevel = 1;
constexpr int kCoarseLevel = 3;
// Absolute floor: below a quarter grey level per pixel of neighbour
// difference at the coarse level there is nothing to track.
constexpr std::int32_t kMinTextureQ4 = 4;
// Relative to the reference (percent). A frame keeping less than this share
// of the reference's coarse texture is fogged out or nearly black.
constexpr std::int32_t kMinTexturePercent = 30;
// A frame with more than this share of the reference's coarse texture, or
// of its sharpness ratio, is not the scene moving: a burst of sensor noise
// or interference (noise lives on the fine level), whose "texture" KLT
// cannot follow and which would drag the reference up.
constexpr std::int32_t kMaxTexturePercent = 400;
constexpr std::int32_t kMaxSharpnessPercent = 250;
// A frame whose sharpness ratio falls below this share of the reference's
// is blurred (camera shake, defocus).
constexpr std::int32_t kMinSharpnessPercent = 80;
// Mean grey outside [1/kExposureJumpRatio, kExposureJumpRatio] times the
// reference's, in percent: an exposure jump rather than a scene change.
constexpr std::int32_t kExposureLowPercent = 75;
constexpr std::int32_t kExposureHighPercent = 133;
// The reference follows accepted frames with weight 1/2^kReferenceShift.
constexpr int kReferenceShift = 2;
constexpr std::int32_t kMaxGainQ8 = 8 * 256;

struct TextureSum {
  std::int64_t sum = 0;
  std::int64_t grey = 0;
  std::int64_t count = 0;
};

TextureSum texture(const ImageView& v) {
  TextureSum t;
  for (int y = 0; y + 1 < v.height; ++y) {
    const std::uint8_t* row = v.row(y);
    const std::uint8_t* below = v.row(y + 1);
    for (int x = 0; x + 1 < v.width; ++x) {
      t.sum += std::abs(row[x + 1] - row[x]) + std::abs(below[x] - row[x]);
      t.grey += row[x];
    }
    t.count += v.width - 1;
  }
  return t;
}

std::int32_t moved(std::int32_t reference, std::int32_t value) {
  return reference + (value - reference) / (1 << kReferenceShift);
}

}  // namespace

FrameQuality measure_frame_quality(const ImagePyramid& pyramid) {
  const int coarse = std::min(kCoarseLevel, pyramid.levels() - 1);
  const int fine = std::min(kFineLevel, coarse);
  const TextureSum c = texture(pyramid.level(coarse));
  const TextureSum f = fine == coarse ? c : texture(pyramid.level(fine));
  FrameQuality q;
  if (c.count == 0 || f.count == 0) return q;
  q.mean_grey = static_cast<std::int32_t>(c.grey / c.count);
  q.texture_q4 = static_cast<std::int32_t>(16 * c.sum / c.count);
  const std::int64_t fine_q4 = 16 * f.sum / f.count;
  q.sharpness_q10 = q.texture_q4 > 0 ? static_cast<std::int32_t>(1024 * fine_q4 / q.texture_q4) : 0;
  return q;
}

const char* to_string(FrameVerdict verdict) {
  switch (verdict) {
    case FrameVerdict::kUsable: return "usable";
    case FrameVerdict::kExposureJump: return "exposure_jump";
    case FrameVerdict::kUnusable: return "unusable";
  }
  return "?";
}

FrameVerdict FrameQualityGate::judge(const FrameQuality& q) const {
  if (q.texture_q4 < kMinTextureQ4) return FrameVerdict::kUnusable;
  if (!have_reference_) return FrameVerdict::kUsable;
  const FrameQuality& r = reference_;
  if (100 * q.texture_q4 < kMinTexturePercent * r.texture_q4) return FrameVerdict::kUnusable;
  if (100 * q.texture_q4 > kMaxTexturePercent * r.texture_q4) return FrameVerdict::kUnusable;
  if (100 * q.sharpness_q10 > kMaxSharpnessPercent * r.sharpness_q10) return FrameVerdict::kUnusable;
  if (100 * q.sharpness_q10 < kMinSharpnessPercent * r.sharpness_q10) return FrameVerdict::kUnusable;
  if (100 * q.mean_grey < kExposureLowPercent * r.mean_grey || 100 * q.mean_grey > kExposureHighPercent * r.mean_grey) {
    return FrameVerdict::kExposureJump;
  }
  return FrameVerdict::kUsable;
}

FrameVerdict FrameQualityGate::judge_next(const FrameQuality& q) {
  const FrameVerdict verdict = judge(q);
  if (verdict != FrameVerdict::kUnusable) {
    unusable_run_ = 0;
    return verdict;
  }
  if (++unusable_run_ <= kReanchorFrames || q.texture_q4 < kMinTextureQ4) return verdict;
  reset();
  return judge(q);
}

void FrameQualityGate::accept(const FrameQuality& q) {
  if (!have_reference_) {
    reference_ = q;
    have_reference_ = true;
    return;
  }
  reference_.mean_grey = moved(reference_.mean_grey, q.mean_grey);
  reference_.texture_q4 = moved(reference_.texture_q4, q.texture_q4);
  reference_.sharpness_q10 = moved(reference_.sharpness_q10, q.sharpness_q10);
}

// The gain matches the texture (contrast scales with exposure), the bias
// then matches the mean.
void FrameQualityGate::exposure_map(const FrameQuality& q, std::int32_t* gain_q8, std::int32_t* bias_grey) const {
  const std::int32_t gain = q.texture_q4 > 0 ? 256 * reference_.texture_q4 / q.texture_q4 : 256;
  *gain_q8 = std::clamp(gain, 1, kMaxGainQ8);
  *bias_grey = reference_.mean_grey - (*gain_q8 * q.mean_grey) / 256;
}

}  // namespace uno
