// ROS 1 bag files, format 2.0 (wiki.ros.org/Bags/Format/2.0), bytes only:
// a record is a header (length-prefixed "name=value" fields) and data,
// each behind a little-endian u32 length. The fields uno reads are the
// op code and the few numbers and names of the bag header, chunk,
// connection, message data and chunk info records.
#pragma once

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <string_view>

namespace uno::dataset {

inline constexpr std::string_view kRosbagMagic = "#ROSBAG V2.0\n";

enum class RosbagOp : std::uint8_t {
  kMessageData = 0x02,
  kBagHeader = 0x03,
  kIndexData = 0x04,
  kChunk = 0x05,
  kChunkInfo = 0x06,
  kConnection = 0x07,
};

// A record's header fields, viewed in place.
class RosbagFields {
 public:
  explicit RosbagFields(std::span<const std::uint8_t> header) : header_(header) {}
  // False if a field's length runs past the header or a field has no '='.
  bool well_formed() const;
  std::optional<std::string_view> text(std::string_view name) const;
  std::optional<std::uint8_t> op() const;
  std::optional<std::uint32_t> u32(std::string_view name) const;
  std::optional<std::uint64_t> u64(std::string_view name) const;
  // A ROS time (u32 seconds, u32 nanoseconds), as nanoseconds.
  std::optional<std::int64_t> time_ns(std::string_view name) const;

 private:
  std::span<const std::uint8_t> header_;
};

inline std::uint32_t read_u32le(const std::uint8_t* p) {
  return std::uint32_t{p[0]} | (std::uint32_t{p[1]} << 8) | (std::uint32_t{p[2]} << 16) | (std::uint32_t{p[3]} << 24);
}

// One record inside a buffer (a chunk's records): header and data views.
struct RosbagRecord {
  std::span<const std::uint8_t> header, data;
  std::size_t bytes = 0;  // the whole record, to step to the next
};

// The record at the start of bytes; nullopt if its lengths run past them.
std::optional<RosbagRecord> parse_rosbag_record(std::span<const std::uint8_t> bytes);

}  // namespace uno::dataset
