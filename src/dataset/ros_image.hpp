// sensor_msgs/Image and sensor_msgs/CompressedImage, as serialised in a
// ROS 1 bag, to an 8-bit grey Image. Image encodings: mono8 (8UC1),
// mono16 (16UC1, its high byte), rgb8, bgr8, rgba8, bgra8 (colour through
// uno's one luma conversion, uno/luma.hpp, as the PNG reader does, so a
// colour frame gives the same grey from a bag as from a file).
// CompressedImage: JPEG or PNG, told by content, through uno's codecs.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <string_view>

#include "uno/image.hpp"
#include "uno/result.hpp"
#include "uno/time.hpp"

namespace uno::dataset {

enum class RosImageType { kImage, kCompressedImage };

inline constexpr std::string_view kRosImageType = "sensor_msgs/Image";
inline constexpr std::string_view kRosCompressedImageType = "sensor_msgs/CompressedImage";

// The header's stamp into stamp_ns and the pixels into gray (which
// allocates only when the size grows). Errors (kInput) name the bag's
// path and the message's index on the topic.
Status decode_ros_image(RosImageType type, std::span<const std::uint8_t> message, const std::string& path,
                        std::uint64_t index, Image* gray, TimeNs* stamp_ns);

}  // namespace uno::dataset
