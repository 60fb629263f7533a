// The camera adapters' raw buffer -> grey conversions (platform/capture:
// GREY, YUYV, UYVY, RGB, BGR, NV12) and the MJPEG decoder (platform/v4l2),
// over buffers of any length and any geometry a driver could report. The
// first 7 bytes are the format, width, height and bytes per line; the rest
// is the buffer. A buffer is converted only when it passes the check the
// adapters make (grey_source_bytes), as a real frame would be.
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <vector>

#include "capture/grey_conversion.hpp"
#include "v4l2/mjpeg_decoder.hpp"

namespace {

enum class Format : std::uint8_t { kGrey, kYuyv, kUyvy, kRgb, kBgr, kNv12, kMjpeg, kCount };

// Bytes of one pixel in a row of the format (MJPEG: none, it is compressed).
std::size_t bytes_per_pixel(Format format) {
  switch (format) {
    case Format::kYuyv:
    case Format::kUyvy: return 2;
    case Format::kRgb:
    case Format::kBgr: return 3;
    default: return 1;
  }
}

// Small enough for tens of thousands of conversions a second, large enough
// for every stride and padding case.
constexpr int kMaxSide = 512;
constexpr std::size_t kGeometryBytes = 7;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size < kGeometryBytes) return 0;
  const auto format = static_cast<Format>(data[0] % static_cast<std::uint8_t>(Format::kCount));
  const int width = (data[1] | data[2] << 8) % (kMaxSide + 1);
  const int height = (data[3] | data[4] << 8) % (kMaxSide + 1);
  const std::size_t bytes_per_line = static_cast<std::size_t>(data[5] | data[6] << 8);
  // The buffer on the heap at its exact length, so that ASan sees a read past it.
  const std::vector<std::uint8_t> buffer(data + kGeometryBytes, data + size);
  std::vector<std::uint8_t> grey(static_cast<std::size_t>(width) * static_cast<std::size_t>(height));
  const std::uint8_t* src = buffer.data();
  std::uint8_t* dst = grey.data();

  if (format == Format::kMjpeg) {
    static uno::platform::MjpegDecoder decoder;
    (void)decoder.decode(src, buffer.size(), width, height, dst);
    return 0;
  }
  const std::size_t row_bytes = static_cast<std::size_t>(width) * bytes_per_pixel(format);
  if (buffer.size() < uno::platform::grey_source_bytes(bytes_per_line, row_bytes, height)) return 0;
  using namespace uno::platform;
  switch (format) {
    case Format::kGrey: grey_from_grey(src, bytes_per_line, width, height, dst); break;
    case Format::kYuyv: grey_from_yuyv(src, bytes_per_line, width, height, dst); break;
    case Format::kUyvy: grey_from_uyvy(src, bytes_per_line, width, height, dst); break;
    case Format::kRgb: grey_from_rgb_bytes(src, bytes_per_line, width, height, dst); break;
    case Format::kBgr: grey_from_bgr_bytes(src, bytes_per_line, width, height, dst); break;
    case Format::kNv12: grey_from_nv12(src, bytes_per_line, width, height, dst); break;
    default: break;
  }
  return 0;
}
