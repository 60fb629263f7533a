// KeyframeImages: the images the photometric term of the window BA reads,
// for the keyframes in the window (and the reference frame a new window
// starts from). Per slot, copies of the first pyramid levels the term uses
// (with the border its sampling reads, backend/keyframe_image.hpp) and the
// keyframe's photometric pixels (backend/photometric_point_selector.hpp),
// chosen once when the keyframe is stored. Only the window's frames are
// kept: kSlots of them, allocated in configure(); store() never allocates.
//
// Slots are found by frame index, so the store follows the window without
// mirroring its ring: a frame is stored before the window takes it (the
// window may still hold its oldest keyframe then, hence one slot more), and
// a slot is reused once its frame has left the window.
#pragma once

#include <array>
#include <cstdint>
#include <vector>

#include "backend/keyframe_image.hpp"
#include "backend/window_capacity.hpp"
#include "frontend/image_pyramid.hpp"
#include "uno/camera/camera.hpp"
#include "uno/result.hpp"
#include "vo/keyframe_window.hpp"

namespace uno {

// Photometric pixels of one keyframe: the window's budget shared by its keyframes.
constexpr int kPhotometricPointsPerKeyframe = kMaxPhotometricPoints / kWindowKeyframes;

struct KeyframeImageSlot {
  bool used = false;
  std::uint64_t frame_index = 0;
  KeyframeImage image;
  int num_points = 0;
  std::array<Vec2, kPhotometricPointsPerKeyframe> uv_px{};  // level-0 pixels
  std::array<Vec2, kPhotometricPointsPerKeyframe> xy{};     // their normalised bearings
};

class KeyframeImages {
 public:
  static constexpr int kSlots = kWindowKeyframes + 1;

  // levels == 0: nothing is kept (the photometric term is off).
  Status configure(int width, int height, int levels);
  bool active() const { return levels_ > 0; }
  void clear();

  // Copies frame_index's pyramid into a slot no frame of `window` uses and
  // selects its photometric pixels.
  void store(std::uint64_t frame_index, const ImagePyramid& pyramid, const KeyframeWindow& window,
             const Camera& camera);
  // nullptr when the frame is not stored.
  const KeyframeImageSlot* find(std::uint64_t frame_index) const;

 private:
  int free_slot(const KeyframeWindow& window) const;

  int levels_ = 0;
  std::array<KeyframeImageSlot, kSlots> slots_{};
  std::array<std::array<std::vector<std::uint8_t>, kMaxPhotometricLevels>, kSlots> storage_;
  std::array<Vec2, kPhotometricPointsPerKeyframe> scratch_px_{};
};

}  // namespace uno
