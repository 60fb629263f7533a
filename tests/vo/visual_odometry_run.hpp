// Runs the internal VisualOdometry over a whole synthetic sequence, for what
// the Odometry facade does not take (a pose expert, a pair scorer): run_vo
// (vo_harness.hpp) with each step's failure a test failure.
#pragma once

#include <memory>
#include <utility>

#include <gtest/gtest.h>

#include "uno/tools/synthetic.hpp"
#include "vo/visual_odometry.hpp"
#include "vo_harness.hpp"

namespace uno::test {

// `frames` frames of `profile`; null (and a test failure) if it cannot be made.
inline std::unique_ptr<SyntheticSequence> sequence_of(MotionProfile profile, int frames) {
  SyntheticConfig config;
  config.profile = profile;
  config.frames = frames;
  auto sequence = SyntheticSequence::create(config);
  EXPECT_TRUE(sequence.ok()) << sequence.error().message;
  return sequence.ok() ? std::move(*sequence) : nullptr;
}

// Configures `vo` with `config` and runs it over every frame of `source`
// into *run (its sink, stats and summary).
inline void run_visual_odometry(VisualOdometry& vo, FrameSource& source, const OdometryConfig& config, VoRun* run) {
  ASSERT_TRUE(vo.configure(config).ok());
  for (;;) {
    auto frame = source.next();
    ASSERT_TRUE(frame.ok());
    if (!frame->has_value()) break;
    ASSERT_TRUE(vo.process(**frame, run->sink).ok());
  }
  ASSERT_TRUE(vo.finish(run->sink).ok());
  run->stats = vo.stats();
  run->summary = vo.summary();
}

}  // namespace uno::test
