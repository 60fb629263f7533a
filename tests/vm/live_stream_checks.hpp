// What the first frames of a live camera must be: numbered from 0, of the
// negotiated size, in increasing CLOCK_MONOTONIC times, and showing the
// driver's test pattern. Shared by the V4L2 and libcamera VM suites.
#pragma once

#include <time.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>

#include <gtest/gtest.h>

#include "uno/frame_source.hpp"
#include "uno/time.hpp"

namespace uno::test {

// How far a frame time may be from CLOCK_MONOTONIC at dequeue: vivid stamps
// the frame's ideal time (stream start + n x period), which runs ahead of
// the clock when TCG emulation makes it late; another clock (realtime: ~1.8e18
// ns) would be decades off.
constexpr TimeNs kMaxClockOffsetNs = 10 * kNsPerSecond;

inline TimeNs monotonic_now_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<TimeNs>(ts.tv_sec) * kNsPerSecond + ts.tv_nsec;
}

// The drivers' test patterns (colour bars, in grey) span more grey levels
// than this; a blank or unconverted frame does not.
inline bool has_texture(const ImageView& image) {
  int lo = 255, hi = 0;
  for (int y = 0; y < image.height; ++y) {
    for (int x = 0; x < image.width; ++x) {
      lo = std::min<int>(lo, image.at(x, y));
      hi = std::max<int>(hi, image.at(x, y));
    }
  }
  return hi - lo > 50;
}

inline void expect_streams(FrameSource& source, int frames, int width, int height) {
  TimeNs previous_ns = 0;
  for (int i = 0; i < frames; ++i) {
    auto frame = source.next();
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    ASSERT_TRUE(frame->has_value());
    const Frame& f = **frame;
    EXPECT_EQ(f.index, static_cast<std::uint64_t>(i));
    EXPECT_EQ(f.image.width, width);
    EXPECT_EQ(f.image.height, height);
    EXPECT_GT(f.t_ns, previous_ns) << "timestamps must increase";
    EXPECT_LT(std::llabs(f.t_ns - monotonic_now_ns()), kMaxClockOffsetNs) << "a CLOCK_MONOTONIC time";
    EXPECT_TRUE(has_texture(f.image));
    previous_ns = f.t_ns;
  }
}

}  // namespace uno::test
