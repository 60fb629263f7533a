// The libcamera side of LibcameraSource: the camera, its configuration, the
// frame buffers (mapped once), the request loop.
#include <libcamera/camera.h>
#include <libcamera/camera_manager.h>
#include <libcamera/framebuffer.h>
#include <libcamera/framebuffer_allocator.h>
#include <libcamera/request.h>
#include <libcamera/stream.h>
#include <poll.h>
#include <sys/mman.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <cerrno>
#include <cstring>
#include <ctime>
#include <string>
#include <vector>

#include "capture/default_camera.hpp"
#include "capture/grey_conversion.hpp"
#include "capture/stop_signals.hpp"
#include "libcamera/camera_manager.hpp"
#include "libcamera/completed_requests.hpp"
#include "libcamera/libcamera_source.hpp"
#include "libcamera/luma_format.hpp"
#include "libcamera/wake_fd.hpp"
#include "uno/image.hpp"

namespace uno::platform {

namespace lc = libcamera;

// Plane 0 of a frame buffer, mapped once at open: every layout uno converts
// has its luma there (the Y plane of the planar formats, the whole image of
// the packed ones).
struct MappedPlane {
  void* map = MAP_FAILED;    // from the start of the fd (mmap offsets must be page-aligned)
  std::size_t map_length = 0;
  const std::uint8_t* data = nullptr;  // map + the plane's offset
  std::size_t length = 0;
};

struct LibcameraSource::Device {
  std::string spec;  // "libcamera:0", as the user typed it
  std::shared_ptr<lc::CameraManager> manager;
  std::shared_ptr<lc::Camera> camera;
  bool acquired = false;
  bool started = false;
  std::unique_ptr<lc::CameraConfiguration> config;
  lc::Stream* stream = nullptr;
  std::unique_ptr<lc::FrameBufferAllocator> allocator;
  std::vector<std::unique_ptr<lc::Request>> requests;  // one per buffer, made at open
  std::array<MappedPlane, kMaxLibcameraBuffers> planes{};
  int buffer_count = 0;
  LibcameraFormat format;
  LumaLayout layout = LumaLayout::kGrey;
  std::size_t stride = 0;
  Image grey;  // the frame next() returns, allocated at open
  std::unique_ptr<StopSignals> stop;  // with stop_on_signals only
  std::unique_ptr<WakeFd> wake;
  CompletedRequests<lc::Request, kMaxLibcameraBuffers> completed;
  std::atomic<bool> lost{false};
  std::atomic<bool> stopping{false};
  std::uint64_t frames = 0;

  // On libcamera's thread: hand the request over, nothing else.
  void on_request_completed(lc::Request* request) {
    if (request->status() == lc::Request::RequestCancelled) {
      // Cancelled while streaming: the pipeline lost the device.
      if (!stopping.load()) lost.store(true);
    } else if (!completed.push(request)) {
      lost.store(true);  // more completions than requests: a broken pipeline
    }
    wake->wake();
  }
  void on_disconnected() {
    lost.store(true);
    wake->wake();
  }

  ~Device() {
    if (camera) {
      camera->requestCompleted.disconnect(this);
      camera->disconnected.disconnect(this);
    }
    if (started) {
      stopping.store(true);
      camera->stop();  // cancels the queued requests, waits for them
    }
    requests.clear();
    for (MappedPlane& p : planes) {
      if (p.map != MAP_FAILED) munmap(p.map, p.map_length);
    }
    if (allocator && stream) allocator->free(stream);
    allocator.reset();
    if (acquired) camera->release();
  }
};

namespace {

// Consecutive frames the pipeline flags as errors before the run stops.
constexpr int kMaxConsecutiveCorruptFrames = 30;

std::string errno_text(int error) { return std::strerror(error); }

std::string name_of(const LibcameraSource::Device& d) { return "camera " + d.spec + " ('" + d.camera->id() + "')"; }

Error lost_error(const LibcameraSource::Device& d) {
  return runtime_error(name_of(d) + " was lost mid-stream (disconnected; unplugged?); the frames before it were kept");
}

Status acquire(LibcameraSource::Device& d) {
  const int ret = d.camera->acquire();
  if (ret == 0) {
    d.acquired = true;
    return ok_status();
  }
  if (ret == -EBUSY) return runtime_error(name_of(d) + " is busy (another program, or this one, has acquired it)");
  if (ret == -ENODEV) return input_error(name_of(d) + " is gone (" + errno_text(-ret) + ")");
  return runtime_error(name_of(d) + ": acquire: " + errno_text(-ret));
}

std::vector<std::string> offered_names(const lc::StreamConfiguration& sc) {
  std::vector<std::string> names;
  for (const lc::PixelFormat& f : sc.formats().pixelformats()) names.push_back(f.toString());
  return names;
}

std::string sizes_text(const lc::StreamConfiguration& sc) {
  std::string text;
  for (const lc::Size& s : sc.formats().sizes(sc.pixelFormat)) text += (text.empty() ? "" : " ") + s.toString();
  if (text.empty()) text = sc.formats().range(sc.pixelFormat).toString();
  return text;
}

Status check_size(const LibcameraSource::Device& d, const lc::StreamConfiguration& sc, const LibcameraRequest& request) {
  if (!request.size) return ok_status();
  if (static_cast<int>(sc.size.width) == request.size->width && static_cast<int>(sc.size.height) == request.size->height) {
    return ok_status();
  }
  return usage_error(name_of(d) + " does not offer " + std::to_string(request.size->width) + "x" +
                     std::to_string(request.size->height) + " in " + d.format.pixel_format + " (nearest: " +
                     sc.size.toString() + "; offered: " + sizes_text(sc) + ")");
}

Status configure(LibcameraSource::Device& d, const LibcameraRequest& request) {
  d.config = d.camera->generateConfiguration({lc::StreamRole::Viewfinder});
  if (!d.config || d.config->empty()) return input_error(name_of(d) + " has no viewfinder stream");
  lc::StreamConfiguration& sc = d.config->at(0);
  auto chosen = choose_luma_format(offered_names(sc), request.pixel_format, d.spec);
  if (!chosen) return chosen.error();
  sc.pixelFormat = lc::PixelFormat::fromString(chosen->name);
  sc.size = lc::Size(static_cast<unsigned>(request.size ? request.size->width : kLibcameraDefaultWidth),
                     static_cast<unsigned>(request.size ? request.size->height : kLibcameraDefaultHeight));
  sc.bufferCount = kLibcameraBuffers;
  if (d.config->validate() == lc::CameraConfiguration::Invalid) {
    return input_error(name_of(d) + " rejects " + chosen->name + " " + sc.size.toString());
  }
  if (sc.pixelFormat.toString() != chosen->name) {
    return input_error(name_of(d) + " replaced " + chosen->name + " by " + sc.pixelFormat.toString());
  }
  d.format = {d.camera->id(), chosen->name, chosen->computed, static_cast<int>(sc.size.width), static_cast<int>(sc.size.height)};
  d.layout = chosen->layout;
  UNO_TRY(check_size(d, sc, request));
  if (sc.bufferCount > static_cast<unsigned>(kMaxLibcameraBuffers)) {
    return runtime_error(name_of(d) + " needs " + std::to_string(sc.bufferCount) + " buffers, uno has room for " +
                         std::to_string(kMaxLibcameraBuffers));
  }
  const int ret = d.camera->configure(d.config.get());
  if (ret == -EBUSY) return runtime_error(name_of(d) + " is busy (configure: another program is streaming from it)");
  if (ret != 0) return runtime_error(name_of(d) + ": configure: " + errno_text(-ret));
  d.stream = sc.stream();
  d.stride = sc.stride;
  return ok_status();
}

Status map_plane(LibcameraSource::Device& d, const lc::FrameBuffer& buffer, MappedPlane& m) {
  const lc::FrameBuffer::Plane& plane = buffer.planes().at(0);
  const std::size_t offset = plane.offset == lc::FrameBuffer::Plane::kInvalidOffset ? 0 : plane.offset;
  m.map_length = offset + plane.length;
  m.map = mmap(nullptr, m.map_length, PROT_READ, MAP_SHARED, plane.fd.get(), 0);
  if (m.map == MAP_FAILED) return runtime_error(name_of(d) + ": mmap: " + errno_text(errno));
  m.data = static_cast<const std::uint8_t*>(m.map) + offset;
  m.length = plane.length;
  return ok_status();
}

Status allocate_buffers(LibcameraSource::Device& d) {
  d.allocator = std::make_unique<lc::FrameBufferAllocator>(d.camera);
  const int count = d.allocator->allocate(d.stream);
  if (count < 0) return runtime_error(name_of(d) + ": cannot allocate frame buffers: " + errno_text(-count));
  const auto& buffers = d.allocator->buffers(d.stream);
  d.buffer_count = std::min<int>(static_cast<int>(buffers.size()), kMaxLibcameraBuffers);
  if (d.buffer_count < 2) return runtime_error(name_of(d) + " granted " + std::to_string(d.buffer_count) + " buffers, uno needs 2");
  for (int i = 0; i < d.buffer_count; ++i) {
    lc::FrameBuffer& buffer = *buffers[static_cast<std::size_t>(i)];
    buffer.setCookie(static_cast<std::uint64_t>(i));  // the index of its mapping
    UNO_TRY(map_plane(d, buffer, d.planes[static_cast<std::size_t>(i)]));
    auto request = d.camera->createRequest(static_cast<std::uint64_t>(i));
    if (!request || request->addBuffer(d.stream, &buffer) != 0) return runtime_error(name_of(d) + ": cannot make a request");
    d.requests.push_back(std::move(request));
  }
  return ok_status();
}

Status start_streaming(LibcameraSource::Device& d) {
  d.camera->requestCompleted.connect(&d, &LibcameraSource::Device::on_request_completed);
  d.camera->disconnected.connect(&d, &LibcameraSource::Device::on_disconnected);
  const int ret = d.camera->start();
  if (ret == -EBUSY) return runtime_error(name_of(d) + " is busy (start: another program is streaming from it)");
  if (ret != 0) return runtime_error(name_of(d) + ": start: " + errno_text(-ret));
  d.started = true;
  for (auto& request : d.requests) {
    const int queued = d.camera->queueRequest(request.get());
    if (queued != 0) return runtime_error(name_of(d) + ": queueRequest: " + errno_text(-queued));
  }
  return ok_status();
}

TimeNs now_monotonic_ns() {
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return static_cast<TimeNs>(ts.tv_sec) * kNsPerSecond + ts.tv_nsec;
}

// Waits (bounded by kLibcameraFrameTimeoutMs) for a completed request; a
// null request is a stop signal: the clean end of the stream.
Result<lc::Request*> wait_for_request(LibcameraSource::Device& d) {
  for (;;) {
    if (lc::Request* request = d.completed.pop()) return request;
    if (d.lost.load()) return lost_error(d);
    std::array<pollfd, 2> fds = {{{d.wake->fd(), POLLIN, 0}, {d.stop ? d.stop->fd() : -1, POLLIN, 0}}};
    const int ready = poll(fds.data(), fds.size(), kLibcameraFrameTimeoutMs);
    if (ready < 0 && errno == EINTR) continue;
    if (ready < 0) return runtime_error(name_of(d) + ": poll: " + errno_text(errno));
    if (ready == 0) {
      return runtime_error(name_of(d) + " delivered no frame within " + std::to_string(kLibcameraFrameTimeoutMs) +
                           " ms (poll timeout)");
    }
    if ((fds[1].revents & POLLIN) != 0 && d.stop->take()) return static_cast<lc::Request*>(nullptr);
    if ((fds[0].revents & POLLIN) != 0) d.wake->drain();
  }
}

// Bytes of one pixel in the luma's plane (grey_source_bytes' row length).
std::size_t plane_bytes_per_pixel(LumaLayout layout) {
  switch (layout) {
    case LumaLayout::kYFirst:
    case LumaLayout::kYSecond: return 2;
    case LumaLayout::kBytesRgb:
    case LumaLayout::kBytesBgr: return 3;
    case LumaLayout::kGrey:
    case LumaLayout::kYPlane: break;
  }
  return 1;
}

Status convert(LibcameraSource::Device& d, const lc::FrameBuffer& buffer) {
  const lc::FrameMetadata& metadata = buffer.metadata();
  if (metadata.status != lc::FrameMetadata::FrameSuccess) return input_error(name_of(d) + " delivered a frame flagged as an error");
  const MappedPlane& m = d.planes[static_cast<std::size_t>(buffer.cookie())];
  const int w = d.format.width;
  const int h = d.format.height;
  const std::size_t needed = grey_source_bytes(d.stride, static_cast<std::size_t>(w) * plane_bytes_per_pixel(d.layout),
                                               h);
  if (m.length < needed) {
    return input_error(name_of(d) + " has a plane of " + std::to_string(m.length) + " bytes, short of " +
                       std::to_string(needed));
  }
  std::uint8_t* dst = d.grey.data();
  switch (d.layout) {
    case LumaLayout::kGrey: grey_from_grey(m.data, d.stride, w, h, dst); break;
    case LumaLayout::kYPlane: grey_from_nv12(m.data, d.stride, w, h, dst); break;
    case LumaLayout::kYFirst: grey_from_yuyv(m.data, d.stride, w, h, dst); break;
    case LumaLayout::kYSecond: grey_from_uyvy(m.data, d.stride, w, h, dst); break;
    case LumaLayout::kBytesRgb: grey_from_rgb_bytes(m.data, d.stride, w, h, dst); break;
    case LumaLayout::kBytesBgr: grey_from_bgr_bytes(m.data, d.stride, w, h, dst); break;
  }
  return ok_status();
}

Status requeue(LibcameraSource::Device& d, lc::Request* request) {
  request->reuse(lc::Request::ReuseBuffers);
  const int ret = d.camera->queueRequest(request);
  if (ret == -ENODEV) return lost_error(d);
  if (ret != 0) return runtime_error(name_of(d) + ": queueRequest: " + errno_text(-ret));
  return ok_status();
}

}  // namespace

Result<std::unique_ptr<LibcameraSource>> LibcameraSource::open(const LibcameraRequest& request) {
  auto d = std::make_unique<Device>();
  d->spec = kLibcameraPrefix + request.camera;
  // Before the manager: its threads must inherit the blocked signals.
  if (request.stop_on_signals) {
    auto stop = StopSignals::install();
    if (!stop) return stop.error();
    d->stop = std::move(*stop);
  }
  auto wake = WakeFd::create();
  if (!wake) return wake.error();
  d->wake = std::move(*wake);
  auto manager = shared_camera_manager();
  if (!manager) return manager.error();
  d->manager = *manager;
  auto camera = find_camera(*d->manager, request.camera);
  if (!camera) return camera.error();
  d->camera = *camera;
  UNO_TRY(acquire(*d));
  UNO_TRY(configure(*d, request));
  d->grey.resize(d->format.width, d->format.height);  // the one frame buffer, allocated here
  UNO_TRY(allocate_buffers(*d));
  UNO_TRY(start_streaming(*d));
  auto guess = default_camera_guess(d->format.width, d->format.height);
  if (!guess) return guess.error();
  return std::unique_ptr<LibcameraSource>(new LibcameraSource(std::move(d), *guess));
}

LibcameraSource::LibcameraSource(std::unique_ptr<Device> device, Camera camera)
    : device_(std::move(device)), camera_(std::move(camera)) {}
LibcameraSource::~LibcameraSource() = default;

const LibcameraFormat& LibcameraSource::format() const { return device_->format; }

std::string LibcameraSource::describe() const {
  const LibcameraFormat& f = device_->format;
  return device_->spec + " (" + f.camera_id + ", " + f.pixel_format + " " + std::to_string(f.width) + "x" +
         std::to_string(f.height) + (f.computed_grey ? ", grey computed from RGB" : "") + ")";
}

Status LibcameraSource::use_calibration(const Camera& camera) {
  const LibcameraFormat& f = device_->format;
  if (camera.width() != f.width || camera.height() != f.height) {
    return usage_error("the calibration is " + std::to_string(camera.width()) + "x" + std::to_string(camera.height()) +
                       ", camera " + device_->spec + " delivers " + std::to_string(f.width) + "x" + std::to_string(f.height) +
                       " (pass --size)");
  }
  camera_ = camera;
  return ok_status();
}

Result<std::optional<Frame>> LibcameraSource::next() {
  Device& d = *device_;
  TimeNs t_ns = 0;
  for (int corrupt = 0;; ++corrupt) {
    auto request = wait_for_request(d);
    if (!request) return request.error();
    if (*request == nullptr) return std::optional<Frame>();
    const lc::FrameBuffer& buffer = *(*request)->findBuffer(d.stream);
    const Status converted = convert(d, buffer);
    t_ns = buffer.metadata().timestamp != 0 ? static_cast<TimeNs>(buffer.metadata().timestamp) : now_monotonic_ns();
    // Back to the camera at once, converted or not: it must never run dry.
    UNO_TRY(requeue(d, *request));
    if (converted) break;
    if (corrupt + 1 >= kMaxConsecutiveCorruptFrames) return converted.error();
  }
  Frame frame;
  frame.index = d.frames++;
  frame.t_ns = t_ns;
  frame.image = d.grey.view();
  return std::optional<Frame>(frame);
}

}  // namespace uno::platform
