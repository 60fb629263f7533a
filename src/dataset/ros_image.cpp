#include "dataset/ros_image.hpp"

#include <cstdio>

#include "dataset/ros_cursor.hpp"
#include "dataset/rosbag_records.hpp"
#include "io/c_file.hpp"
#include "io/gray_conversion.hpp"
#include "io/image_format.hpp"
#include "io/jpeg_codec.hpp"
#include "io/png_codec.hpp"
#include "uno/luma.hpp"

namespace uno::dataset {
namespace {

// Built only for an error: no string per frame.
std::string where(const std::string& path, std::uint64_t index) {
  return path + ": image message " + std::to_string(index);
}

struct PixelLayout {
  int channels = 0, bytes_per_sample = 1;
  int r = 0, g = 0, b = 0;  // channel of each colour
};

bool layout_of(std::string_view encoding, PixelLayout* layout) {
  if (encoding == "mono8" || encoding == "8UC1")
    *layout = {1, 1, 0, 0, 0};
  else if (encoding == "mono16" || encoding == "16UC1")
    *layout = {1, 2, 0, 0, 0};
  else if (encoding == "rgb8")
    *layout = {3, 1, 0, 1, 2};
  else if (encoding == "bgr8")
    *layout = {3, 1, 2, 1, 0};
  else if (encoding == "rgba8")
    *layout = {4, 1, 0, 1, 2};
  else if (encoding == "bgra8")
    *layout = {4, 1, 2, 1, 0};
  else
    return false;
  return true;
}

void row_to_gray(const std::uint8_t* src, int width, const PixelLayout& l, bool big_endian, std::uint8_t* gray) {
  if (l.channels == 1 && l.bytes_per_sample == 2) {
    for (int x = 0; x < width; ++x) gray[x] = src[2 * x + (big_endian ? 0 : 1)];
  } else if (l.channels == 1) {
    for (int x = 0; x < width; ++x) gray[x] = src[x];
  } else {
    for (int x = 0; x < width; ++x) {
      const std::uint8_t* px = src + x * l.channels;
      gray[x] = luma_bt601(px[l.r], px[l.g], px[l.b]);
    }
  }
}

Status decode_raw(RosCursor& c, const std::string& path, std::uint64_t index, Image* gray) {
  std::uint32_t height = 0, width = 0, step = 0;
  std::uint8_t big_endian = 0;
  std::string_view encoding;
  std::span<const std::uint8_t> data;
  if (!c.u32(&height) || !c.u32(&width) || !c.text(&encoding) || !c.u8(&big_endian) || !c.u32(&step) ||
      !c.bytes(&data)) {
    return input_error(where(path, index) + ": truncated sensor_msgs/Image");
  }
  PixelLayout layout;
  if (!layout_of(encoding, &layout)) {
    return input_error(where(path, index) + ": image encoding '" + std::string(encoding) +
                       "' is not supported (mono8, mono16, rgb8, bgr8, rgba8, bgra8)");
  }
  const std::uint64_t row_bytes = std::uint64_t{width} *
                                  static_cast<std::uint64_t>(layout.channels * layout.bytes_per_sample);
  if (width == 0 || height == 0 || width > 16384 || height > 16384 || step < row_bytes ||
      std::uint64_t{step} * height > data.size()) {
    return input_error(where(path, index) + ": image size " + std::to_string(width) + "x" + std::to_string(height) +
                       ", step " + std::to_string(step) + " does not match its " + std::to_string(data.size()) +
                       " bytes");
  }
  gray->resize(static_cast<int>(width), static_cast<int>(height));
  for (std::uint32_t y = 0; y < height; ++y) {
    row_to_gray(data.data() + std::size_t{y} * step, static_cast<int>(width), layout, big_endian != 0,
                gray->row(static_cast<int>(y)));
  }
  return ok_status();
}

// Through a memory stream, so the codecs that read FILE* decode it as they decode a file.
Status decode_compressed(RosCursor& c, const std::string& path, std::uint64_t index, Image* gray) {
  std::string_view format;
  std::span<const std::uint8_t> data;
  if (!c.text(&format) || !c.bytes(&data))
    return input_error(where(path, index) + ": truncated sensor_msgs/CompressedImage");
  if (data.empty()) return input_error(where(path, index) + ": empty sensor_msgs/CompressedImage");
  io::CFile file(::fmemopen(const_cast<std::uint8_t*>(data.data()), data.size(), "rb"));
  if (!file) return runtime_error(where(path, index) + ": cannot open the image in memory");
  const auto kind = io::sniff_image_format(file.get(), path);
  if (!kind)
    return input_error(where(path, index) + ": CompressedImage format '" + std::string(format) +
                       "' is neither JPEG nor PNG");
  return *kind == io::ImageFormat::kPng ? io::decode_png_gray(file.get(), path, io::kFullSampleBits, gray)
                                        : io::decode_jpeg_gray(file.get(), path, gray);
}

}  // namespace

Status decode_ros_image(RosImageType type, std::span<const std::uint8_t> message, const std::string& path,
                        std::uint64_t index, Image* gray, TimeNs* stamp_ns) {
  RosCursor c(message);
  if (!c.header(stamp_ns)) return input_error(where(path, index) + ": truncated message header");
  return type == RosImageType::kImage ? decode_raw(c, path, index, gray) : decode_compressed(c, path, index, gray);
}

}  // namespace uno::dataset
