#include "vo/keyframe_images.hpp"

#include <cstring>

#include "backend/photometric_pattern.hpp"
#include "backend/photometric_point_selector.hpp"

namespace uno {

namespace {

std::size_t at(int i) { return static_cast<std::size_t>(i); }

// Level l of a w x h image, as the pyramid sizes it.
int level_side(int side, int l) {
  for (int i = 0; i < l; ++i) side = (side + 1) / 2;
  return side;
}

}  // namespace

Status KeyframeImages::configure(int width, int height, int levels) {
  levels_ = levels;
  if (levels < 0 || levels > kMaxPhotometricLevels) return usage_error("keyframe images: levels out of range");
  for (int s = 0; s < kSlots; ++s) {
    for (int l = 0; l < levels; ++l) {
      const int stride = level_side(width, l) + 2 * kImageBorderPx;
      storage_[at(s)][at(l)].assign(at(stride * (level_side(height, l) + 2 * kImageBorderPx)), 0);
    }
  }
  clear();
  return ok_status();
}

void KeyframeImages::clear() {
  for (KeyframeImageSlot& slot : slots_) slot.used = false;
}

int KeyframeImages::free_slot(const KeyframeWindow& window) const {
  for (int s = 0; s < kSlots; ++s) {
    const KeyframeImageSlot& slot = slots_[at(s)];
    if (!slot.used) return s;
    bool in_window = false;
    for (int k = 0; k < window.size(); ++k) in_window = in_window || window.record(k).frame_index == slot.frame_index;
    if (!in_window) return s;
  }
  return -1;  // cannot happen: the window holds at most kSlots - 1 frames
}

void KeyframeImages::store(std::uint64_t frame_index, const ImagePyramid& pyramid, const KeyframeWindow& window,
                           const Camera& camera) {
  if (!active()) return;
  const int s = free_slot(window);
  if (s < 0) return;
  KeyframeImageSlot& slot = slots_[at(s)];
  slot.used = true;
  slot.frame_index = frame_index;
  slot.image.num_levels = levels_;
  for (int l = 0; l < levels_; ++l) {
    // The level with kImageBorderPx of the pyramid's (wider) replicated border.
    const ImageView src = pyramid.level(l);
    const int stride = src.width + 2 * kImageBorderPx;
    std::uint8_t* dst = storage_[at(s)][at(l)].data();
    for (int y = -kImageBorderPx; y < src.height + kImageBorderPx; ++y) {
      std::memcpy(dst + static_cast<std::ptrdiff_t>(y + kImageBorderPx) * stride, src.row(y) - kImageBorderPx,
                  at(stride));
    }
    slot.image.level[at(l)] = {dst + kImageBorderPx * stride + kImageBorderPx, src.width, src.height, stride};
  }
  // Far enough from the border that the coarsest level's pattern is inside.
  const int margin_px = kPatternReachPx << (levels_ - 1);
  const int n = select_gradient_pixels(pyramid.level(0), margin_px, scratch_px_);
  slot.num_points = 0;
  for (int i = 0; i < n; ++i) {
    Vec2 xy;
    if (!camera.undistort(scratch_px_[at(i)], &xy)) continue;
    slot.uv_px[at(slot.num_points)] = scratch_px_[at(i)];
    slot.xy[at(slot.num_points++)] = xy;
  }
}

const KeyframeImageSlot* KeyframeImages::find(std::uint64_t frame_index) const {
  for (const KeyframeImageSlot& slot : slots_) {
    if (slot.used && slot.frame_index == frame_index) return &slot;
  }
  return nullptr;
}

}  // namespace uno
