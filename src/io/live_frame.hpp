// LiveFrame: what the VO thread hands the live view's sender (and the MCAP
// file's writer) about one frame (the image at full size, the tracked features, the stage times so
// far), and the downsampling the sender applies before sending it. The
// VO thread only copies (rows, a few hundred points, one StageProfile) into
// a slot sized at start-up; scaling and encoding are the sender's.
#pragma once

#include <array>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "uno/frame.hpp"
#include "uno/image_view.hpp"
#include "uno/odometry.hpp"
#include "uno/stage_profile.hpp"
#include "uno/time.hpp"

namespace uno::io {

// The sent image fits in this box (aspect kept; never enlarged): enough to
// see what is tracked, ~77 kB a frame at most before base64.
inline constexpr int kLiveImageMaxWidth = 320;
inline constexpr int kLiveImageMaxHeight = 240;
// At most this often (a view of the run, not a recording of the camera: the
// pose channels are per frame). The live view counts it on the wall clock, the
// MCAP file on the frames' capture times (a replay's file is the same every run).
inline constexpr std::chrono::milliseconds kLiveImagePeriod{200};
// Features copied per frame; OdometryConfig::max_features defaults to 400.
inline constexpr std::size_t kMaxLiveFeatures = 1024;
// Slots between VO and sender: one each side and one queued.
inline constexpr std::size_t kLiveFrameSlots = 3;

struct LiveFrame {
  std::uint64_t index = 0;
  TimeNs t_ns = 0;
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // width * height, sized before the run
  std::array<TrackedFeature, kMaxLiveFeatures> features{};
  std::size_t feature_count = 0;
  StageProfile stages{};     // the odometry's profile so far
  std::uint64_t frames = 0;  // frames the odometry had processed

  void configure(int image_width, int image_height);
  // The VO thread's copy: false (nothing copied) if the image is not of the configured size.
  bool copy_image(const ImageView& image);
  // The VO thread's copy of frame and what odometry made of it (after
  // process()); false, and the slot as it was, for an image of another size.
  bool capture(const Frame& frame, const Odometry& odometry);
};

struct LiveImageSize {
  int width = 0, height = 0;
};
LiveImageSize live_image_size(int width, int height);

// Box-filter downsampling of a width x height image to out_size (each
// output pixel the rounded mean of the source pixels it covers). column_sums
// holds width entries (scratch).
void downsample(std::span<const std::uint8_t> pixels, int width, int height, LiveImageSize out_size,
                std::span<std::uint32_t> column_sums, std::span<std::uint8_t> out);

}  // namespace uno::io
