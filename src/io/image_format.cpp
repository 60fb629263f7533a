#include "io/image_format.hpp"

#include <array>
#include <cstddef>
#include <cstdint>
#include <cstring>

namespace uno::io {
namespace {

constexpr std::array<std::uint8_t, 8> kPngSignature = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n'};
// SOI marker followed by the first marker's 0xFF: every JPEG (JFIF, Exif,
// raw) starts this way.
constexpr std::array<std::uint8_t, 3> kJpegSignature = {0xFF, 0xD8, 0xFF};

template <std::size_t N>
bool starts_with(const std::uint8_t* bytes, std::size_t count, const std::array<std::uint8_t, N>& magic) {
  return count >= N && std::memcmp(bytes, magic.data(), N) == 0;
}

// A file shorter than the magic that agrees with it as far as it goes is a
// cut-off image rather than some other kind of file.
template <std::size_t N>
bool is_prefix_of(const std::uint8_t* bytes, std::size_t count, const std::array<std::uint8_t, N>& magic) {
  return count > 0 && count < N && std::memcmp(bytes, magic.data(), count) == 0;
}

}  // namespace

Result<ImageFormat> sniff_image_format(std::FILE* file, const std::string& path) {
  std::array<std::uint8_t, kPngSignature.size()> head{};
  const std::size_t count = std::fread(head.data(), 1, head.size(), file);
  if (std::fseek(file, 0, SEEK_SET) != 0) return input_error(path + ": cannot rewind the file");
  if (count == 0) return input_error(path + ": empty file, not an image");
  if (starts_with(head.data(), count, kPngSignature)) return ImageFormat::kPng;
  if (starts_with(head.data(), count, kJpegSignature)) return ImageFormat::kJpeg;
  if (is_prefix_of(head.data(), count, kPngSignature) || is_prefix_of(head.data(), count, kJpegSignature)) {
    return input_error(path + ": truncated image file (" + std::to_string(count) + " bytes)");
  }
  return input_error(path + ": not an image (neither PNG nor JPEG signature)");
}

}  // namespace uno::io
