#include "v4l2/v4l2_ioctl.hpp"

namespace uno::platform {

std::vector<OfferedFormat> enumerate_formats(int fd) {
  std::vector<OfferedFormat> offered;
  v4l2_fmtdesc desc{};
  desc.type = V4L2_BUF_TYPE_VIDEO_CAPTURE;
  for (desc.index = 0; xioctl(fd, VIDIOC_ENUM_FMT, &desc) == 0; ++desc.index) {
    offered.push_back({desc.pixelformat, reinterpret_cast<const char*>(desc.description)});
  }
  return offered;
}

std::string frame_sizes_text(int fd, std::uint32_t fourcc) {
  std::string text;
  v4l2_frmsizeenum size{};
  size.pixel_format = fourcc;
  for (size.index = 0; xioctl(fd, VIDIOC_ENUM_FRAMESIZES, &size) == 0; ++size.index) {
    if (size.type != V4L2_FRMSIZE_TYPE_DISCRETE) {
      const v4l2_frmsize_stepwise& s = size.stepwise;
      return std::to_string(s.min_width) + "x" + std::to_string(s.min_height) + ".." + std::to_string(s.max_width) + "x" +
             std::to_string(s.max_height);
    }
    if (!text.empty()) text += ' ';
    text += std::to_string(size.discrete.width) + "x" + std::to_string(size.discrete.height);
  }
  return text.empty() ? "sizes not listed" : text;
}

}  // namespace uno::platform
