// A libcamera camera ("libcamera:0", "libcamera:platform/vimc.0 Sensor B")
// as a live FrameSource.
//
// open() starts the process's CameraManager (camera_manager.hpp), picks the
// camera by index or id, acquires it, configures one Viewfinder stream in
// the offered format that carries the luma with the fewest bytes per pixel
// (luma_format.hpp) at the requested size, allocates and maps
// kLibcameraBuffers frame buffers once, and queues one request per buffer.
// libcamera completes requests on its own thread: the handler only puts the
// request into a fixed-capacity queue and wakes next() through an eventfd
// (completed_requests.hpp; no allocation of ours per frame). next() waits
// (poll, kFrameTimeoutMs, next to the stop signals' fd), converts the buffer
// into a grey image allocated at open, and requeues the request with its
// buffer (Request::reuse). Frame times are the buffer's timestamp (ns,
// CLOCK_MONOTONIC: the V4L2 driver's), the pipeline's clock.
//
// This header names no libcamera header (pimpl), so the CLI may include it.
//
// Errors, with the exit codes of the V4L2 adapter (ErrorCode):
//   no such camera (lists the ones present)                  kInput (3)
//   requested pixel format or size not offered (lists them)  kUsage (2)
//   none of the formats uno converts offered (lists them)    kInput (3)
//   camera busy (acquired by this or another process; another
//   process's camera is missing from libcamera's list, see
//   camera_manager.hpp)                                      kRuntime (4)
//   no frame within kFrameTimeoutMs                          kRuntime (4)
//   camera disconnected mid-stream (the run keeps its frames) kRuntime (4)
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "uno/camera/camera.hpp"
#include "uno/frame_source.hpp"
#include "uno/result.hpp"
#include "uno/tools/calibration_io.hpp"

namespace uno::platform {

// Frame buffers (and requests) in flight: one being converted, the rest
// queued, as the V4L2 adapter's kMmapBuffers.
constexpr int kLibcameraBuffers = 4;
// A pipeline may insist on more; more than this is refused (the completion
// queue and the mappings are sized by it).
constexpr int kMaxLibcameraBuffers = 8;
// The same stall limit and default size as the V4L2 adapter.
constexpr int kLibcameraFrameTimeoutMs = 5000;
constexpr int kLibcameraDefaultWidth = 640;
constexpr int kLibcameraDefaultHeight = 480;
constexpr const char* kLibcameraPrefix = "libcamera:";

struct LibcameraRequest {
  std::string camera;                // after "libcamera:": an index ("0") or a camera id
  std::string pixel_format;          // libcamera's name ("NV12"); empty: the preferred offered one
  std::optional<ImageSize> size;     // none: kLibcameraDefault*, adjusted by the pipeline
  // SIGINT/SIGTERM end the stream cleanly (capture/stop_signals.hpp); open()
  // must then run on the main thread before any thread (libcamera's too) starts.
  bool stop_on_signals = false;
};

struct LibcameraFormat {
  std::string camera_id;     // "platform/vimc.0 Sensor B"
  std::string pixel_format;  // "BGR888"
  bool computed_grey = false;  // grey computed from colour (RGB), not read out
  int width = 0;
  int height = 0;
};

class LibcameraSource final : public FrameSource {
 public:
  static Result<std::unique_ptr<LibcameraSource>> open(const LibcameraRequest& request);
  ~LibcameraSource() override;
  LibcameraSource(const LibcameraSource&) = delete;
  LibcameraSource& operator=(const LibcameraSource&) = delete;

  SourceMode mode() const override { return SourceMode::kLive; }
  const Camera& camera() const override { return camera_; }
  std::string describe() const override;
  std::optional<std::uint64_t> frame_count() const override { return std::nullopt; }
  Result<std::optional<Frame>> next() override;

  const LibcameraFormat& format() const;
  // Replaces the default pinhole guess; the calibration must be of the configured size.
  Status use_calibration(const Camera& camera);

  struct Device;  // the libcamera side (libcamera_device.cpp)

 private:
  LibcameraSource(std::unique_ptr<Device> device, Camera camera);
  std::unique_ptr<Device> device_;
  Camera camera_;
};

}  // namespace uno::platform
