// V4L2 ioctl helpers shared by the capture source and the camera listing.
// Includes Linux headers: for platform/v4l2's .cpp files only.
#pragma once

#include <linux/videodev2.h>
#include <sys/ioctl.h>

#include <cerrno>
#include <string>
#include <vector>

#include "v4l2/format_negotiation.hpp"

namespace uno::platform {

// ioctl, retried when a signal interrupts it (the capture thread may get one).
inline int xioctl(int fd, unsigned long request, void* arg) {
  int r = 0;
  do {
    r = ioctl(fd, request, arg);
  } while (r != 0 && errno == EINTR);
  return r;
}

// VIDIOC_ENUM_FMT over the single-planar capture queue.
std::vector<OfferedFormat> enumerate_formats(int fd);

// "640x480 1280x720" (discrete sizes) or "16x16..1920x1080" (a range), for listings.
std::string frame_sizes_text(int fd, std::uint32_t fourcc);

}  // namespace uno::platform
