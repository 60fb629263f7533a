// LatestMessages: the channels of which only the newest message matters
// (the image, its features and its calibration). The sender thread formats
// them once (io/live_frame_encoder.hpp); each subscribed client sends the
// version that is current when its socket can take it, so a slow client
// skips images instead of queueing them. Sender thread only.
#pragma once

#include "foxglove_ws/foxglove_protocol.hpp"
#include "io/live_frame_encoder.hpp"

namespace uno::platform {

using LatestMessage = io::EncodedMessage;

struct LatestMessages {
  const LatestMessage* image = nullptr;  // not owned (the encoder's); nullptr: none
  const LatestMessage* features = nullptr;
  const LatestMessage* calibration = nullptr;

  // nullptr for channels that are not sent this way.
  const LatestMessage* of(LiveChannel channel) const {
    switch (channel) {
      case LiveChannel::kImage: return image;
      case LiveChannel::kFeatures: return features;
      case LiveChannel::kCalibration: return calibration;
      default: return nullptr;
    }
  }
};

}  // namespace uno::platform
