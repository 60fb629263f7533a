#include "v4l2/camera_list.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <optional>

#include "v4l2/v4l2_ioctl.hpp"

namespace uno::platform {
namespace {

constexpr const char* kDeviceDir = "/dev";
constexpr const char* kVideoPrefix = "video";

// N of "videoN", for numeric order (video10 after video9).
std::optional<int> video_number(const std::string& name) {
  if (name.rfind(kVideoPrefix, 0) != 0) return std::nullopt;
  const std::string digits = name.substr(std::strlen(kVideoPrefix));
  if (digits.empty() || !std::all_of(digits.begin(), digits.end(), [](char c) { return c >= '0' && c <= '9'; })) return std::nullopt;
  return std::stoi(digits);
}

std::vector<ListedFormat> list_formats(int fd) {
  std::vector<ListedFormat> formats;
  for (const OfferedFormat& f : enumerate_formats(fd)) {
    formats.push_back({fourcc_text(f.fourcc), f.description, frame_sizes_text(fd, f.fourcc), format_of_fourcc(f.fourcc).has_value()});
  }
  return formats;
}

// nullopt: not a capture device (metadata nodes, outputs, codecs).
std::optional<ListedCamera> describe_node(const std::string& path) {
  ListedCamera camera;
  camera.path = path;
  const int fd = ::open(path.c_str(), O_RDWR | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) {
    camera.card = std::string("cannot open: ") + std::strerror(errno);
    return camera;
  }
  v4l2_capability cap{};
  std::optional<ListedCamera> result;
  if (xioctl(fd, VIDIOC_QUERYCAP, &cap) == 0) {
    const std::uint32_t caps = (cap.capabilities & V4L2_CAP_DEVICE_CAPS) != 0 ? cap.device_caps : cap.capabilities;
    if ((caps & V4L2_CAP_VIDEO_CAPTURE) != 0) {
      camera.card = reinterpret_cast<const char*>(cap.card);
      camera.driver = reinterpret_cast<const char*>(cap.driver);
      camera.bus = reinterpret_cast<const char*>(cap.bus_info);
      camera.formats = list_formats(fd);
      result = camera;
    }
  }
  ::close(fd);
  return result;
}

}  // namespace

std::vector<ListedCamera> list_v4l2_cameras() {
  std::vector<std::pair<int, std::string>> nodes;
  std::error_code ec;
  for (const auto& entry : std::filesystem::directory_iterator(kDeviceDir, ec)) {
    const std::string name = entry.path().filename().string();
    if (auto n = video_number(name)) nodes.emplace_back(*n, entry.path().string());
  }
  std::sort(nodes.begin(), nodes.end());
  std::vector<ListedCamera> cameras;
  for (const auto& node : nodes) {
    if (auto camera = describe_node(node.second)) cameras.push_back(std::move(*camera));
  }
  return cameras;
}

}  // namespace uno::platform
