#include "io/unolog_header.hpp"

#include <algorithm>
#include <cstring>

#include "io/crc32.hpp"
#include "io/image_limits.hpp"
#include "io/little_endian.hpp"

namespace uno::io {

std::vector<std::uint8_t> encode_unolog_header(const UnologHeader& header) {
  const std::size_t description_bytes = std::min(header.description.size(), kMaxDescriptionBytes);
  const std::size_t total = kMinHeaderBytes + description_bytes;
  std::vector<std::uint8_t> bytes(total, 0);
  std::uint8_t* p = bytes.data();
  std::copy(kUnologMagic.begin(), kUnologMagic.end(), p);
  store_u32_le(p + kHeaderVersionOffset, kUnologFormatVersion);
  store_u32_le(p + kHeaderBytesOffset, static_cast<std::uint32_t>(total));
  store_u32_le(p + kHeaderPixelFormatOffset, static_cast<std::uint32_t>(header.pixel_format));
  store_u32_le(p + kHeaderCameraModelOffset, static_cast<std::uint32_t>(camera_model_code(header.intrinsics.type)));
  store_u32_le(p + kHeaderWidthOffset, static_cast<std::uint32_t>(header.intrinsics.width));
  store_u32_le(p + kHeaderHeightOffset, static_cast<std::uint32_t>(header.intrinsics.height));
  const CameraIntrinsics& k = header.intrinsics;
  const double pinhole[4] = {k.fx, k.fy, k.cx, k.cy};
  for (int i = 0; i < 4; ++i) store_f64_le(p + kHeaderIntrinsicsOffset + 8 * i, pinhole[i]);
  for (int i = 0; i < kMaxDistortionCoeffs; ++i) {
    store_f64_le(p + kHeaderDistortionOffset + 8 * static_cast<std::size_t>(i), k.dist[static_cast<std::size_t>(i)]);
  }
  store_u64_le(p + kHeaderFrameCountOffset, header.frame_count);
  store_u32_le(p + kHeaderDescriptionSizeOffset, static_cast<std::uint32_t>(description_bytes));
  std::memcpy(p + kHeaderDescriptionOffset, header.description.data(), description_bytes);
  const std::size_t crc_offset = total - kCrcBytes;
  store_u32_le(p + crc_offset, crc32(p, crc_offset));
  return bytes;
}

bool has_unolog_magic(std::span<const std::uint8_t> bytes) {
  return bytes.size() >= kUnologMagic.size() && std::equal(kUnologMagic.begin(), kUnologMagic.end(), bytes.begin());
}

Result<std::uint32_t> decode_unolog_preamble(std::span<const std::uint8_t> preamble, const std::string& path) {
  if (!has_unolog_magic(preamble)) return input_error(path + ": not a uno replay log (the file does not start with the .unolog magic)");
  if (preamble.size() < kHeaderPreambleBytes) return input_error(path + ": header truncated (file ends at byte " + std::to_string(preamble.size()) + ")");
  const std::uint32_t version = load_u32_le(preamble.data() + kHeaderVersionOffset);
  if (version == 0) return input_error(path + ": invalid format version 0");
  if (version > kUnologFormatVersion) {
    return input_error(path + ": format version " + std::to_string(version) + " is newer than this uno reads (up to " +
                       std::to_string(kUnologFormatVersion) + "); replay it with a newer uno");
  }
  const std::uint32_t header_bytes = load_u32_le(preamble.data() + kHeaderBytesOffset);
  if (header_bytes < kMinHeaderBytes || header_bytes > kMaxHeaderBytes) {
    return input_error(path + ": header size " + std::to_string(header_bytes) + " bytes is outside " +
                       std::to_string(kMinHeaderBytes) + ".." + std::to_string(kMaxHeaderBytes) + " (corrupt header)");
  }
  return header_bytes;
}

Result<UnologHeader> decode_unolog_header(std::span<const std::uint8_t> bytes, const std::string& path) {
  auto header_bytes = decode_unolog_preamble(bytes, path);
  if (!header_bytes) return header_bytes.error();
  if (bytes.size() < *header_bytes) {
    return input_error(path + ": header truncated (" + std::to_string(*header_bytes) + " bytes, the file has " +
                       std::to_string(bytes.size()) + ")");
  }
  const std::uint8_t* p = bytes.data();
  const std::size_t crc_offset = *header_bytes - kCrcBytes;
  const std::uint32_t stored_crc = load_u32_le(p + crc_offset);
  const std::uint32_t computed_crc = crc32(p, crc_offset);
  if (stored_crc != computed_crc) {
    return input_error(path + ": header " + crc_mismatch_text(stored_crc, computed_crc));
  }
  // From here on the bytes are as written: a bad value is a writer bug or a
  // log from an incompatible tool, not line noise.
  const std::uint32_t description_bytes = load_u32_le(p + kHeaderDescriptionSizeOffset);
  if (kMinHeaderBytes + description_bytes != *header_bytes) {
    return input_error(path + ": description of " + std::to_string(description_bytes) + " bytes does not fit the " +
                       std::to_string(*header_bytes) + "-byte header");
  }
  UnologHeader header;
  header.format_version = load_u32_le(p + kHeaderVersionOffset);
  const std::uint32_t pixel_code = load_u32_le(p + kHeaderPixelFormatOffset);
  const auto pixel_format = pixel_format_from_code(pixel_code);
  if (!pixel_format) return input_error(path + ": unsupported pixel format code " + std::to_string(pixel_code));
  header.pixel_format = *pixel_format;
  const std::uint32_t model_code = load_u32_le(p + kHeaderCameraModelOffset);
  const auto model = camera_model_from_code(model_code);
  if (!model) return input_error(path + ": unknown camera model code " + std::to_string(model_code));
  CameraIntrinsics& k = header.intrinsics;
  k.type = *model;
  const std::uint32_t width = load_u32_le(p + kHeaderWidthOffset);
  const std::uint32_t height = load_u32_le(p + kHeaderHeightOffset);
  if (!image_size_supported(static_cast<long>(width), static_cast<long>(height))) {
    return input_error(path + ": image size " + std::to_string(width) + "x" + std::to_string(height) + " is not supported");
  }
  k.width = static_cast<int>(width);
  k.height = static_cast<int>(height);
  k.fx = load_f64_le(p + kHeaderIntrinsicsOffset);
  k.fy = load_f64_le(p + kHeaderIntrinsicsOffset + 8);
  k.cx = load_f64_le(p + kHeaderIntrinsicsOffset + 16);
  k.cy = load_f64_le(p + kHeaderIntrinsicsOffset + 24);
  for (int i = 0; i < kMaxDistortionCoeffs; ++i) {
    k.dist[static_cast<std::size_t>(i)] = load_f64_le(p + kHeaderDistortionOffset + 8 * static_cast<std::size_t>(i));
  }
  header.frame_count = load_u64_le(p + kHeaderFrameCountOffset);
  header.description.assign(reinterpret_cast<const char*>(p + kHeaderDescriptionOffset), description_bytes);
  return header;
}

}  // namespace uno::io
