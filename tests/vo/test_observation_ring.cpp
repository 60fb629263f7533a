// ObservationRing: FIFO order and per-frame observations across wrap-around.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdint>

#include "vo/observation_ring.hpp"

namespace uno {
namespace {

struct Tag {
  int value = 0;
};

TEST(ObservationRing, KeepsOrderAndObservationsAcrossWrapAround) {
  ObservationRing<Tag, 3> ring;
  ring.configure(4);
  for (int frame = 0; frame < 7; ++frame) {
    if (ring.full()) ring.pop_front();
    // Frame f saw tracks f, f+1 (ascending ids) at x = id, y = f.
    const std::array<std::uint32_t, 2> ids = {static_cast<std::uint32_t>(frame), static_cast<std::uint32_t>(frame + 1)};
    const std::array<Vec2, 2> xy = {Vec2(frame, frame), Vec2(frame + 1, frame)};
    ring.push(Tag{frame}, ids, xy);
  }
  ASSERT_EQ(ring.size(), 3);
  for (int k = 0; k < 3; ++k) {
    const int frame = 4 + k;
    EXPECT_EQ(ring.record(k).value, frame);
    ASSERT_EQ(ring.ids(k).size(), 2u);
    EXPECT_EQ(ring.ids(k)[1], static_cast<std::uint32_t>(frame + 1));
    EXPECT_EQ(ring.xy_norm(k)[1], Vec2(frame + 1, frame));
  }
}

TEST(ObservationRing, StoresAtMostMaxTracksPerFrame) {
  ObservationRing<Tag, 2> ring;
  ring.configure(2);
  const std::array<std::uint32_t, 3> ids = {1, 2, 3};
  const std::array<Vec2, 3> xy = {Vec2(1, 0), Vec2(2, 0), Vec2(3, 0)};
  ring.push(Tag{0}, ids, xy);
  EXPECT_EQ(ring.ids(0).size(), 2u);
}

TEST(ObservationRing, SamplesFollowTheirFrameAndDefaultToNaN) {
  ObservationRing<Tag, 2> ring;
  ring.configure(3, /*with_samples=*/true);
  const std::array<std::uint32_t, 3> ids = {1, 2, 3};
  const std::array<Vec2, 3> xy = {Vec2(1, 0), Vec2(2, 0), Vec2(3, 0)};
  const std::array<float, 3> samples = {0.5f, 1.5f, 2.5f};
  ring.push(Tag{0}, ids, xy, samples);
  ring.push(Tag{1}, ids, xy, std::span<const float>(samples.data(), 1));
  ring.pop_front();
  ring.push(Tag{2}, ids, xy, samples);  // reuses frame 0's slot
  ASSERT_EQ(ring.samples(0).size(), 3u);
  EXPECT_EQ(ring.samples(0)[0], 0.5f);
  EXPECT_TRUE(std::isnan(ring.samples(0)[1])) << "missing samples are NaN, not the slot's old values";
  EXPECT_TRUE(std::isnan(ring.samples(0)[2]));
  EXPECT_EQ(ring.samples(1)[2], 2.5f);

  ObservationRing<Tag, 2> plain;
  plain.configure(3);
  plain.push(Tag{0}, ids, xy, samples);
  EXPECT_TRUE(plain.samples(0).empty());
}

}  // namespace
}  // namespace uno
