#include "io/unolog_reader.hpp"

#include <algorithm>
#include <array>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <utility>

#include "core/seconds_text.hpp"
#include "io/crc32.hpp"
#include "io/little_endian.hpp"

namespace uno::io {
namespace {

std::string size_text(int width, int height) { return std::to_string(width) + "x" + std::to_string(height); }

}  // namespace

bool looks_like_unolog(const std::string& path) {
  CFile file(std::fopen(path.c_str(), "rb"));
  if (!file) return false;
  std::array<std::uint8_t, kUnologMagic.size()> magic{};
  const std::size_t got = std::fread(magic.data(), 1, magic.size(), file.get());
  return has_unolog_magic(std::span<const std::uint8_t>(magic.data(), got));
}

Result<std::unique_ptr<UnologReader>> UnologReader::open(const std::string& path) {
  auto file = open_for_reading(path);
  if (!file) return file.error();
  std::FILE* f = file->get();

  std::vector<std::uint8_t> bytes(kHeaderPreambleBytes);
  const std::size_t got = std::fread(bytes.data(), 1, bytes.size(), f);
  if (std::ferror(f)) return input_error(path + ": read error (" + std::strerror(errno) + ")");
  auto header_bytes = decode_unolog_preamble(std::span<const std::uint8_t>(bytes.data(), got), path);
  if (!header_bytes) return header_bytes.error();
  bytes.resize(*header_bytes);
  const std::size_t rest = *header_bytes - kHeaderPreambleBytes;
  const std::size_t got_rest = std::fread(bytes.data() + kHeaderPreambleBytes, 1, rest, f);
  if (std::ferror(f)) return input_error(path + ": read error (" + std::strerror(errno) + ")");
  bytes.resize(kHeaderPreambleBytes + got_rest);
  auto header = decode_unolog_header(bytes, path);
  if (!header) return header.error();

  auto camera = Camera::create(header->intrinsics);
  if (!camera) return input_error(path + ": header: " + camera.error().message);
  std::unique_ptr<UnologReader> reader(new UnologReader(std::move(*file), path, std::move(*header), *camera));
  reader->next_offset_ = *header_bytes;
  return reader;
}

UnologReader::UnologReader(CFile file, std::string path, UnologHeader header, const Camera& camera)
    : file_(std::move(file)), path_(std::move(path)), header_(std::move(header)), camera_(camera) {
  // decode_unolog_header accepted the size, so the payload fits its field.
  const std::uint32_t payload = payload_bytes(header_.pixel_format, camera_.width(), camera_.height()).value_or(0);
  record_.resize(kRecordOverheadBytes + payload);
}

Status UnologReader::use_calibration(const Camera& camera) {
  if (camera.width() != camera_.width() || camera.height() != camera_.height()) {
    return input_error(path_ + ": the calibration is for " + size_text(camera.width(), camera.height()) +
                       ", the log's frames are " + size_text(camera_.width(), camera_.height()));
  }
  camera_ = camera;
  return ok_status();
}

std::string UnologReader::describe() const {
  return "replay log: " + path_ + " (recorded from " +
         (header_.description.empty() ? "an unnamed source" : header_.description) + ")";
}

std::optional<std::uint64_t> UnologReader::frame_count() const {
  if (header_.frame_count == kUnknownFrameCount) return std::nullopt;
  return header_.frame_count;
}

namespace {

std::string seconds_text(TimeNs t_ns) {
  char buf[kMaxSecondsTextChars + 1];
  format_seconds_text(buf, sizeof buf, t_ns);
  return buf;
}

}  // namespace

Error UnologReader::record_error(const std::string& what) {
  failure_ = input_error(path_ + ": record " + std::to_string(next_record_) + " at byte " +
                         std::to_string(next_offset_) + ": " + what);
  return *failure_;
}

Result<std::optional<Frame>> UnologReader::next() {
  if (failure_) return *failure_;
  std::FILE* f = file_.get();
  const bool count_known = header_.frame_count != kUnknownFrameCount;
  if (count_known && next_record_ == header_.frame_count) {
    // A closed log ends exactly after its last record; anything further is
    // damage (e.g. two recordings concatenated), not frames to replay.
    if (std::fgetc(f) == EOF) return std::optional<Frame>{};
    return record_error("unexpected data after the header's " + std::to_string(header_.frame_count) + " records");
  }
  const std::size_t got = std::fread(record_.data(), 1, record_.size(), f);
  if (got != record_.size()) {
    if (std::ferror(f)) return record_error(std::string("read error (") + std::strerror(errno) + ")");
    if (got == 0 && !count_known) return std::optional<Frame>{};  // an unclosed log ends at any record boundary
    return record_error("truncated (" + std::to_string(got) + " of " + std::to_string(record_.size()) + " bytes" +
                        (count_known ? ", header says " + std::to_string(header_.frame_count) + " records)" : ")"));
  }
  const std::size_t crc_offset = record_.size() - kCrcBytes;
  const std::uint32_t stored = load_u32_le(record_.data() + crc_offset);
  const std::uint32_t computed = crc32(record_.data(), crc_offset);
  // The CRC first: a damaged length or marker shows as what it is, damage.
  if (stored != computed) return record_error(crc_mismatch_text(stored, computed));
  if (!std::equal(kRecordMarker.begin(), kRecordMarker.end(), record_.begin()))
    return record_error("bad record marker");
  const std::uint32_t payload = load_u32_le(record_.data() + kRecordPayloadSizeOffset);
  if (payload != crc_offset - kRecordHeaderBytes) {
    return record_error("payload of " + std::to_string(payload) + " bytes, " +
                        size_text(camera_.width(), camera_.height()) + " " + to_string(header_.pixel_format) +
                        " frames have " + std::to_string(crc_offset - kRecordHeaderBytes));
  }
  Frame frame;
  frame.index = load_u64_le(record_.data() + kRecordFrameIndexOffset);
  frame.t_ns = load_i64_le(record_.data() + kRecordTimeOffset);
  // As a dataset's times file: the odometry's motion model divides by the
  // time between frames, so a repeated or backward time is damage too.
  if (previous_t_ns_ && frame.t_ns <= *previous_t_ns_) {
    return record_error("time " + seconds_text(frame.t_ns) + " s does not come after the previous record's " +
                        seconds_text(*previous_t_ns_) + " s (times must strictly increase)");
  }
  previous_t_ns_ = frame.t_ns;
  frame.image = ImageView{record_.data() + kRecordHeaderBytes, camera_.width(), camera_.height(), camera_.width()};
  ++next_record_;
  next_offset_ += record_.size();
  return std::optional<Frame>(frame);
}

}  // namespace uno::io
