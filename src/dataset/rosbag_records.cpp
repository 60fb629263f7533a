#include "dataset/rosbag_records.hpp"

#include <cstring>

namespace uno::dataset {
namespace {

// Calls f(name, value) for each field until f returns true; false if malformed.
template <typename F>
bool for_each_field(std::span<const std::uint8_t> header, F&& f) {
  for (std::size_t at = 0; at < header.size();) {
    if (header.size() - at < 4) return false;
    const std::uint32_t length = read_u32le(header.data() + at);
    at += 4;
    if (length > header.size() - at) return false;
    const std::string_view field(reinterpret_cast<const char*>(header.data() + at), length);
    at += length;
    const std::size_t eq = field.find('=');
    if (eq == std::string_view::npos) return false;
    if (f(field.substr(0, eq), field.substr(eq + 1))) return true;
  }
  return true;
}

}  // namespace

bool RosbagFields::well_formed() const {
  return for_each_field(header_, [](std::string_view, std::string_view) { return false; });
}

std::optional<std::string_view> RosbagFields::text(std::string_view name) const {
  std::optional<std::string_view> found;
  for_each_field(header_, [&](std::string_view n, std::string_view value) {
    if (n == name) found = value;
    return found.has_value();
  });
  return found;
}

std::optional<std::uint8_t> RosbagFields::op() const {
  const auto v = text("op");
  if (!v || v->size() != 1) return std::nullopt;
  return static_cast<std::uint8_t>((*v)[0]);
}

std::optional<std::uint32_t> RosbagFields::u32(std::string_view name) const {
  const auto v = text(name);
  if (!v || v->size() != 4) return std::nullopt;
  return read_u32le(reinterpret_cast<const std::uint8_t*>(v->data()));
}

std::optional<std::uint64_t> RosbagFields::u64(std::string_view name) const {
  const auto v = text(name);
  if (!v || v->size() != 8) return std::nullopt;
  const auto* p = reinterpret_cast<const std::uint8_t*>(v->data());
  return std::uint64_t{read_u32le(p)} | (std::uint64_t{read_u32le(p + 4)} << 32);
}

std::optional<std::int64_t> RosbagFields::time_ns(std::string_view name) const {
  const auto v = u64(name);
  if (!v) return std::nullopt;
  const std::uint32_t sec = static_cast<std::uint32_t>(*v), nsec = static_cast<std::uint32_t>(*v >> 32);
  return static_cast<std::int64_t>(sec) * 1'000'000'000 + nsec;
}

std::optional<RosbagRecord> parse_rosbag_record(std::span<const std::uint8_t> bytes) {
  if (bytes.size() < 4) return std::nullopt;
  const std::uint32_t header_bytes = read_u32le(bytes.data());
  if (header_bytes > bytes.size() - 4 || bytes.size() - 4 - header_bytes < 4) return std::nullopt;
  const std::uint32_t data_bytes = read_u32le(bytes.data() + 4 + header_bytes);
  if (data_bytes > bytes.size() - 8 - header_bytes) return std::nullopt;
  RosbagRecord record;
  record.header = bytes.subspan(4, header_bytes);
  record.data = bytes.subspan(8 + header_bytes, data_bytes);
  record.bytes = 8 + std::size_t{header_bytes} + data_bytes;
  return record;
}

}  // namespace uno::dataset
