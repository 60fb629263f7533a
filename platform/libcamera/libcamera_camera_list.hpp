// `uno cameras`, the libcamera part: the cameras libcamera sees, with the
// formats and sizes of their viewfinder stream. No libcamera header here
// (the CLI includes it).
#pragma once

#include <string>
#include <vector>

namespace uno::platform {

struct LibcameraListedFormat {
  std::string name;        // libcamera's, "BGR888"
  std::string sizes;       // "640x480 1280x720" or "16x16-4096x2160"
  bool converted = false;  // one uno captures in
};

struct LibcameraListedCamera {
  std::string spec;  // "libcamera:0"
  std::string id;    // "platform/vimc.0 Sensor B"
  std::vector<LibcameraListedFormat> formats;
  std::string note;  // why the formats are missing (busy, no viewfinder), else empty
};

std::vector<LibcameraListedCamera> list_libcamera_cameras();

}  // namespace uno::platform
