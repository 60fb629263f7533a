#include "vm/loopback_producer.hpp"

#include <fcntl.h>
#include <linux/videodev2.h>
#include <sys/ioctl.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstring>

#include "v4l2/camera_list.hpp"

namespace uno::test {

std::string find_loopback() {
  for (const auto& camera : platform::list_v4l2_cameras()) {
    if (camera.driver == "v4l2 loopback") return camera.path;
  }
  return "";
}

void LoopbackProducer::pause() {
  stop_.store(true);
  if (writer_.joinable()) writer_.join();
}

LoopbackProducer::~LoopbackProducer() {
  pause();
  if (fd_ >= 0) ::close(fd_);
}

std::string LoopbackProducer::start(const std::string& device, std::uint32_t fourcc, int width, int height,
                                    std::vector<std::uint8_t> frame) {
  frame_ = std::move(frame);
  fd_ = ::open(device.c_str(), O_RDWR);
  if (fd_ < 0) return "open " + device + ": " + std::strerror(errno);
  v4l2_format f{};
  f.type = V4L2_BUF_TYPE_VIDEO_OUTPUT;
  f.fmt.pix.pixelformat = fourcc;
  f.fmt.pix.width = static_cast<std::uint32_t>(width);
  f.fmt.pix.height = static_cast<std::uint32_t>(height);
  f.fmt.pix.field = V4L2_FIELD_NONE;
  if (ioctl(fd_, VIDIOC_S_FMT, &f) != 0) return std::string("VIDIOC_S_FMT (output): ") + std::strerror(errno);
  // The first write makes the capture side ready: before it, it offers no format.
  if (::write(fd_, frame_.data(), frame_.size()) < 0) return std::string("write: ") + std::strerror(errno);
  writer_ = std::thread([this] {
    while (!stop_.load()) {
      std::this_thread::sleep_for(std::chrono::milliseconds(kFramePeriodMs));
      if (::write(fd_, frame_.data(), frame_.size()) < 0) break;
    }
  });
  return "";
}

}  // namespace uno::test
