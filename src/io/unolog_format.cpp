#include "io/unolog_format.hpp"

namespace uno::io {

const char* to_string(PixelFormat format) {
  switch (format) {
    case PixelFormat::kGray8:
      return "gray8";
  }
  return "unknown";
}

std::optional<PixelFormat> pixel_format_from_code(std::uint32_t code) {
  if (code == static_cast<std::uint32_t>(PixelFormat::kGray8)) return PixelFormat::kGray8;
  return std::nullopt;
}

std::optional<std::uint32_t> payload_bytes(PixelFormat format, int width, int height) {
  if (width <= 0 || height <= 0) return std::nullopt;
  std::uint64_t bytes_per_pixel = 0;
  switch (format) {
    case PixelFormat::kGray8:
      bytes_per_pixel = 1;
      break;
  }
  const std::uint64_t bytes = static_cast<std::uint64_t>(width) * static_cast<std::uint64_t>(height) * bytes_per_pixel;
  if (bytes == 0 || bytes > 0xFFFFFFFFu) return std::nullopt;
  return static_cast<std::uint32_t>(bytes);
}

CameraModelCode camera_model_code(CameraModelType type) {
  switch (type) {
    case CameraModelType::kPinhole:
      return CameraModelCode::kPinhole;
    case CameraModelType::kRadTan:
      return CameraModelCode::kRadTan;
    case CameraModelType::kKannalaBrandt:
      return CameraModelCode::kKannalaBrandt;
  }
  return CameraModelCode::kPinhole;  // unreachable: every enumerator is handled
}

std::optional<CameraModelType> camera_model_from_code(std::uint32_t code) {
  switch (static_cast<CameraModelCode>(code)) {
    case CameraModelCode::kPinhole:
      return CameraModelType::kPinhole;
    case CameraModelCode::kRadTan:
      return CameraModelType::kRadTan;
    case CameraModelCode::kKannalaBrandt:
      return CameraModelType::kKannalaBrandt;
  }
  return std::nullopt;
}

}  // namespace uno::io
