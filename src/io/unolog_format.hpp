// The replay log format (.unolog), version 1: a recorded image stream that
// `uno run` replays bit for bit on any machine.
//
// Every multi-byte field is little-endian and written field by field
// (io/little_endian.hpp), never as a memcpy'd struct, so a log written on
// one architecture reads on any other. f64 = IEEE-754 binary64 bit pattern.
// CRC32 = CRC-32/IEEE (zlib's crc32, io/crc32.hpp).
//
// File = header, then records until the end of the file.
//
// Header (120 + D bytes):
//   offset  size  field
//        0     8  magic 89 55 4E 4F 4C 4F 47 0A ("\x89UNOLOG\n": the high
//                 byte catches 7-bit transfers, the \n line-ending rewrites)
//        8     4  u32 format_version (1)
//       12     4  u32 header_bytes: the whole header, this CRC included
//       16     4  u32 pixel_format (PixelFormat below)
//       20     4  u32 camera_model (CameraModelCode below)
//       24     4  u32 width  (pixels)
//       28     4  u32 height (pixels)
//       32    32  f64 fx, fy, cx, cy
//       64    40  f64 dist[5]: radtan k1 k2 p1 p2 k3; Kannala-Brandt k1..k4
//                 and 0; pinhole zeros (stored as the camera holds them)
//      104     8  u64 frame_count: records in the file, or 2^64-1 = unknown.
//                 Written as unknown and patched when the writer closes
//                 cleanly, so a recording cut short by a crash still reads.
//      112     4  u32 D = description bytes (at most kMaxDescriptionBytes)
//      116     D  description: UTF-8, no terminator (where the frames came
//                 from, e.g. "kitti layout: /data/06")
//    116+D     4  u32 CRC32 of header bytes [0, 116+D)
//
// Record (28 + P bytes), one per frame:
//        0     4  marker "UREC" (55 52 45 43)
//        4     4  u32 P = payload bytes (gray8: width * height)
//        8     8  u64 frame_index: the source's frame index (RANSAC seeds
//                 derive from it, so a replay must keep it)
//       16     8  i64 t_ns: capture time, nanoseconds
//       24     P  pixels: rows top to bottom, packed (no padding)
//     24+P     4  u32 CRC32 of record bytes [0, 24+P)
//
// "Record N" in messages is the 0-based position of the record in the file;
// "byte B" is the offset of its first byte from the start of the file.
//
// Versioning: a reader reads every format_version up to its own and refuses
// a newer one by name. A change to the layout above bumps the version.
// A new pixel format does not: it is a new PixelFormat code, with its
// payload size rule in payload_bytes() (P is per record, so a compressed
// format such as MJPEG fits the same record layout); a reader that does not
// know a code refuses the log naming it.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <optional>

#include "uno/camera/camera.hpp"

namespace uno::io {

constexpr std::array<std::uint8_t, 8> kUnologMagic = {0x89, 'U', 'N', 'O', 'L', 'O', 'G', '\n'};
constexpr std::uint32_t kUnologFormatVersion = 1;
constexpr const char* kUnologExtension = ".unolog";

// Header field offsets (version 1).
constexpr std::size_t kHeaderVersionOffset = 8;
constexpr std::size_t kHeaderBytesOffset = 12;
constexpr std::size_t kHeaderPixelFormatOffset = 16;
constexpr std::size_t kHeaderCameraModelOffset = 20;
constexpr std::size_t kHeaderWidthOffset = 24;
constexpr std::size_t kHeaderHeightOffset = 28;
constexpr std::size_t kHeaderIntrinsicsOffset = 32;  // fx fy cx cy
constexpr std::size_t kHeaderDistortionOffset = 64;
constexpr std::size_t kHeaderFrameCountOffset = 104;
constexpr std::size_t kHeaderDescriptionSizeOffset = 112;
constexpr std::size_t kHeaderDescriptionOffset = 116;
// magic + version + header_bytes: enough to tell a log and its version.
constexpr std::size_t kHeaderPreambleBytes = 16;
constexpr std::size_t kCrcBytes = 4;
constexpr std::size_t kMinHeaderBytes = kHeaderDescriptionOffset + kCrcBytes;
// Long enough for any path-based description; bounds what a corrupt
// header_bytes field can make the reader allocate.
constexpr std::size_t kMaxDescriptionBytes = 4096;
constexpr std::size_t kMaxHeaderBytes = kMinHeaderBytes + kMaxDescriptionBytes;

constexpr std::uint64_t kUnknownFrameCount = ~std::uint64_t{0};

// Record field offsets (version 1).
constexpr std::array<std::uint8_t, 4> kRecordMarker = {'U', 'R', 'E', 'C'};
constexpr std::size_t kRecordPayloadSizeOffset = 4;
constexpr std::size_t kRecordFrameIndexOffset = 8;
constexpr std::size_t kRecordTimeOffset = 16;
constexpr std::size_t kRecordHeaderBytes = 24;
constexpr std::size_t kRecordOverheadBytes = kRecordHeaderBytes + kCrcBytes;

// Stored codes are spelled out, never an enum's ordinal, so that reordering
// an enum in the code cannot change the file format. 0 is never valid: an
// all-zero header fails loudly.
enum class PixelFormat : std::uint32_t {
  kGray8 = 1,  // 8-bit grey, 1 byte per pixel
};
const char* to_string(PixelFormat format);
std::optional<PixelFormat> pixel_format_from_code(std::uint32_t code);
// Payload bytes of one frame; nullopt if that does not fit in the u32 field.
std::optional<std::uint32_t> payload_bytes(PixelFormat format, int width, int height);

enum class CameraModelCode : std::uint32_t {
  kPinhole = 1,
  kRadTan = 2,
  kKannalaBrandt = 3,
};
CameraModelCode camera_model_code(CameraModelType type);
std::optional<CameraModelType> camera_model_from_code(std::uint32_t code);

}  // namespace uno::io
