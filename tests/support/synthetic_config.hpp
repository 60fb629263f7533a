// The synthetic sequence a test asks for by its motion, length and image
// size, the rest (seed 1, no depth) left at SyntheticConfig's defaults.
#pragma once

#include "uno/tools/synthetic.hpp"

namespace uno::test {

inline SyntheticConfig synthetic_config(MotionProfile profile, int frames, int width, int height) {
  SyntheticConfig config;
  config.profile = profile;
  config.frames = frames;
  config.width = width;
  config.height = height;
  return config;
}

}  // namespace uno::test
