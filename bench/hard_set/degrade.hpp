// The hard evaluation set's degradations (issue 25, item 5): what makes the
// geometric VO lose frames or accuracy (motion blur, exposure jumps, black
// frames, a low-texture stretch), applied to already rendered or recorded
// frames. Integer arithmetic only: the set is the same bytes on every run.
#pragma once

#include <cstdint>

#include "uno/image.hpp"

namespace uno::hard_set {

enum class Degradation : std::uint8_t { kNone, kMotionBlur, kDark, kBright, kBlack, kLowTexture };

const char* to_string(Degradation d);

// What frame `index` of `count` kept frames gets. The first fifth stays
// clean so that the odometry can initialise; the rest mixes every kind.
Degradation degradation_of(int index, int count);

// Applies `d` in place. Blur lengths scale with the image width (640 px reference).
void apply(Degradation d, Image& image);

}  // namespace uno::hard_set
