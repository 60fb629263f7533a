// The replay log's header (layout in io/unolog_format.hpp): what a log says
// about its stream, and its exact byte form.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "io/unolog_format.hpp"
#include "uno/camera/camera.hpp"
#include "uno/result.hpp"

namespace uno::io {

struct UnologHeader {
  std::uint32_t format_version = kUnologFormatVersion;
  PixelFormat pixel_format = PixelFormat::kGray8;
  CameraIntrinsics intrinsics;  // width/height are the frames' size
  std::uint64_t frame_count = kUnknownFrameCount;
  std::string description;      // at most kMaxDescriptionBytes
};

// The header's bytes, CRC included. The description must already fit
// (the writer shortens it); the layout is always the current version's.
std::vector<std::uint8_t> encode_unolog_header(const UnologHeader& header);

// True if `bytes` starts with the log magic (a file shorter than the magic
// is not a log).
bool has_unolog_magic(std::span<const std::uint8_t> bytes);

// Checks the first kHeaderPreambleBytes (magic, a version this build reads,
// a plausible header size) and returns header_bytes. Errors are kInput,
// "PATH: what is wrong".
Result<std::uint32_t> decode_unolog_preamble(std::span<const std::uint8_t> preamble, const std::string& path);

// Decodes and validates a whole header (CRC, codes, image size); the
// camera parameters themselves are validated by Camera::create.
Result<UnologHeader> decode_unolog_header(std::span<const std::uint8_t> bytes, const std::string& path);

}  // namespace uno::io
