// Which of the formats a device offers uno captures in: a pure function
// over the device's list (VIDIOC_ENUM_FMT), so that it is tested without a
// device. Without a request, the cheapest conversion to grey wins:
// GREY (a copy) > NV12 (the Y plane) > YUYV (every other byte) > MJPG (a
// JPEG decode per frame).
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "uno/result.hpp"
#include "v4l2/pixel_format.hpp"

namespace uno::platform {

struct OfferedFormat {
  std::uint32_t fourcc = 0;
  std::string description;  // the driver's, e.g. "YUYV 4:2:2"
};

// "GREY (8-bit Greyscale), YUYV (YUYV 4:2:2)": what the error messages list.
std::string offered_formats_text(const std::vector<OfferedFormat>& offered);

// The requested format if offered (usage error listing the offer if not),
// else the preferred one uno converts (input error listing the offer if none).
Result<CapturePixelFormat> choose_pixel_format(const std::vector<OfferedFormat>& offered,
                                               std::optional<CapturePixelFormat> requested, const std::string& device);

}  // namespace uno::platform
