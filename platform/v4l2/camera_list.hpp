// `uno cameras`: the V4L2 capture devices attached, with what they offer.
// No Linux header here (the CLI includes it).
#pragma once

#include <string>
#include <vector>

namespace uno::platform {

struct ListedFormat {
  std::string fourcc;       // "YUYV"
  std::string description;  // the driver's
  std::string sizes;        // "640x480 1280x720" or "16x16..1920x1080"
  bool converted = false;   // one uno captures in (GREY, YUYV, NV12, MJPG)
};

struct ListedCamera {
  std::string path;    // "/dev/video0"
  std::string card;    // "vivid", "HD Webcam C615"
  std::string driver;  // "vivid", "uvcvideo"
  std::string bus;     // "platform:vivid-000", "usb-0000:00:14.0-1"
  std::vector<ListedFormat> formats;
};

// Every /dev/videoN that is a single-planar capture device, by N; nodes that
// cannot be opened (busy, no permission) are listed with the reason in card.
std::vector<ListedCamera> list_v4l2_cameras();

}  // namespace uno::platform
