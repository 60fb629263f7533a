#include "io/unolog_writer.hpp"

#include <array>
#include <cerrno>
#include <cstring>
#include <utility>

#include "io/crc32.hpp"
#include "io/little_endian.hpp"

namespace uno::io {
namespace {

// Cuts at most `limit` bytes without splitting a UTF-8 sequence (a
// continuation byte is 10xxxxxx), so the stored description stays valid text.
std::string shorten_utf8(const std::string& text, std::size_t limit) {
  if (text.size() <= limit) return text;
  std::size_t cut = limit;
  while (cut > 0 && (static_cast<unsigned char>(text[cut]) & 0xC0u) == 0x80u) --cut;
  return text.substr(0, cut);
}

}  // namespace

Result<std::unique_ptr<UnologWriter>> UnologWriter::create(const std::string& path, const Camera& camera,
                                                           const std::string& description, PixelFormat pixel_format) {
  const auto payload = payload_bytes(pixel_format, camera.width(), camera.height());
  if (!payload) {
    return runtime_error(path + ": " + std::to_string(camera.width()) + "x" + std::to_string(camera.height()) + " " +
                         to_string(pixel_format) + " frames do not fit a replay log record");
  }
  UnologHeader header;
  header.pixel_format = pixel_format;
  header.intrinsics = camera.intrinsics();
  header.description = shorten_utf8(description, kMaxDescriptionBytes);
  const std::vector<std::uint8_t> bytes = encode_unolog_header(header);

  auto file = open_for_writing(path);
  if (!file) return file.error();
  std::unique_ptr<UnologWriter> writer(
      new UnologWriter(std::move(*file), path, std::move(header), *payload, bytes.size()));
  if (std::fwrite(bytes.data(), 1, bytes.size(), writer->file_.get()) != bytes.size() ||
      std::fflush(writer->file_.get()) != 0) {
    return writer->write_failed("cannot write the header").error();
  }
  return writer;
}

UnologWriter::UnologWriter(CFile file, std::string path, UnologHeader header, std::uint32_t payload_bytes,
                           std::uint64_t header_bytes)
    : file_(std::move(file)),
      path_(std::move(path)),
      header_(std::move(header)),
      payload_bytes_(payload_bytes),
      bytes_(header_bytes) {}

Status UnologWriter::write_failed(const char* what) {
  const int err = errno;
  return runtime_error(path_ + ": " + what + " (" + (err != 0 ? std::strerror(err) : "write error") + ")");
}

Status UnologWriter::write(const Frame& frame) {
  if (!file_) return runtime_error(path_ + ": write after close");
  const ImageView& image = frame.image;
  if (image.width != header_.intrinsics.width || image.height != header_.intrinsics.height || image.data == nullptr) {
    return runtime_error(path_ + ": frame " + std::to_string(frame.index) + " is " + std::to_string(image.width) + "x" +
                         std::to_string(image.height) + ", the log's camera is " +
                         std::to_string(header_.intrinsics.width) + "x" + std::to_string(header_.intrinsics.height));
  }
  std::array<std::uint8_t, kRecordHeaderBytes> head{};
  std::copy(kRecordMarker.begin(), kRecordMarker.end(), head.begin());
  store_u32_le(head.data() + kRecordPayloadSizeOffset, payload_bytes_);
  store_u64_le(head.data() + kRecordFrameIndexOffset, frame.index);
  store_i64_le(head.data() + kRecordTimeOffset, frame.t_ns);

  std::FILE* f = file_.get();
  Crc32 crc;
  crc.update(head.data(), head.size());
  errno = 0;
  if (std::fwrite(head.data(), 1, head.size(), f) != head.size()) return write_failed("cannot write a record");
  // Row by row: the view may be padded (stride > width); the log never is.
  const auto row_bytes = static_cast<std::size_t>(image.width);
  for (int y = 0; y < image.height; ++y) {
    crc.update(image.row(y), row_bytes);
    if (std::fwrite(image.row(y), 1, row_bytes, f) != row_bytes) return write_failed("cannot write a record");
  }
  std::array<std::uint8_t, kCrcBytes> trailer{};
  store_u32_le(trailer.data(), crc.value());
  if (std::fwrite(trailer.data(), 1, trailer.size(), f) != trailer.size() || std::fflush(f) != 0) {
    return write_failed("cannot write a record");
  }
  ++records_;
  bytes_ += kRecordOverheadBytes + payload_bytes_;
  return ok_status();
}

Status UnologWriter::close() {
  if (!file_) return ok_status();
  std::FILE* f = file_.get();
  // The count goes in only now, so that a log whose writer never got here
  // says "unknown" instead of promising records that are not there.
  header_.frame_count = records_;
  const std::vector<std::uint8_t> bytes = encode_unolog_header(header_);
  if (std::fseek(f, 0, SEEK_SET) == 0) {
    errno = 0;
    if (std::fwrite(bytes.data(), 1, bytes.size(), f) != bytes.size()) return write_failed("cannot update the header");
  }
  errno = 0;
  const int flushed = std::fflush(f);
  const int closed = std::fclose(file_.release());
  if (flushed != 0 || closed != 0) return write_failed("cannot close");
  return ok_status();
}

}  // namespace uno::io
