// RosCursor: reads the ROS 1 serialisation of a message in a bag
// (little-endian integers and floats, u32-prefixed strings and arrays),
// each read false once the bytes run out. For sensor_msgs/Image and
// CompressedImage (ros_image.hpp) and CameraInfo (ros_camera_info.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <cstring>
#include <span>
#include <string_view>

#include "dataset/rosbag_records.hpp"
#include "uno/time.hpp"

namespace uno::dataset {

class RosCursor {
 public:
  explicit RosCursor(std::span<const std::uint8_t> bytes) : bytes_(bytes) {}
  bool u32(std::uint32_t* v) {
    if (bytes_.size() - at_ < 4) return false;
    *v = read_u32le(bytes_.data() + at_);
    at_ += 4;
    return true;
  }
  bool u8(std::uint8_t* v) {
    if (at_ >= bytes_.size()) return false;
    *v = bytes_[at_++];
    return true;
  }
  // float64, as the little-endian IEEE 754 bytes it is stored as.
  bool f64(double* v) {
    if (bytes_.size() - at_ < 8) return false;
    std::uint64_t bits = 0;
    for (int i = 0; i < 8; ++i)
      bits |= static_cast<std::uint64_t>(bytes_[at_ + static_cast<std::size_t>(i)]) << (8 * i);
    std::memcpy(v, &bits, sizeof *v);
    at_ += 8;
    return true;
  }
  bool bytes(std::span<const std::uint8_t>* v) {
    std::uint32_t n = 0;
    if (!u32(&n) || n > bytes_.size() - at_) return false;
    *v = bytes_.subspan(at_, n);
    at_ += n;
    return true;
  }
  bool text(std::string_view* v) {
    std::span<const std::uint8_t> b;
    if (!bytes(&b)) return false;
    *v = std::string_view(reinterpret_cast<const char*>(b.data()), b.size());
    return true;
  }
  // std_msgs/Header: seq, stamp (sec, nsec), frame_id.
  bool header(TimeNs* stamp_ns) {
    std::uint32_t seq = 0, sec = 0, nsec = 0;
    std::string_view frame_id;
    if (!u32(&seq) || !u32(&sec) || !u32(&nsec) || !text(&frame_id)) return false;
    *stamp_ns = static_cast<TimeNs>(sec) * 1'000'000'000 + nsec;
    return true;
  }

 private:
  std::span<const std::uint8_t> bytes_;
  std::size_t at_ = 0;
};

}  // namespace uno::dataset
