// UnologWriter: records a frame stream into a replay log (.unolog, layout
// in io/unolog_format.hpp).
//
// Each record is flushed to the OS as soon as it is written, so a recorder
// that crashes or is killed keeps every frame before the last; such a log
// says "frame count unknown" and reads to its last intact record. close()
// writes the frame count into the header when the file is seekable.
//
// write() allocates nothing: the record header and its CRC are built in
// fixed arrays and the pixels go from the frame's view straight to stdio.
#pragma once

#include <cstdint>
#include <memory>
#include <string>

#include "io/c_file.hpp"
#include "io/unolog_header.hpp"
#include "uno/camera/camera.hpp"
#include "uno/frame.hpp"
#include "uno/result.hpp"

namespace uno::io {

class UnologWriter {
 public:
  // Creates (truncates) path and writes the header. A description longer
  // than kMaxDescriptionBytes is shortened at a UTF-8 character boundary.
  // Errors: kRuntime naming the file.
  static Result<std::unique_ptr<UnologWriter>> create(const std::string& path, const Camera& camera,
                                                      const std::string& description,
                                                      PixelFormat pixel_format = PixelFormat::kGray8);
  // Without close(), the file stays a valid log of unknown frame count.
  ~UnologWriter() = default;
  UnologWriter(const UnologWriter&) = delete;
  UnologWriter& operator=(const UnologWriter&) = delete;

  // Appends one record. A frame whose size differs from the camera's is a
  // kRuntime error (nothing is written); so is a failed write (disk full).
  Status write(const Frame& frame);

  // Patches the frame count into the header, then closes the file. A
  // non-seekable output (a pipe) keeps "unknown". Further writes fail.
  Status close();

  std::uint64_t records_written() const { return records_; }
  std::uint64_t bytes_written() const { return bytes_; }
  const std::string& path() const { return path_; }

 private:
  UnologWriter(CFile file, std::string path, UnologHeader header, std::uint32_t payload_bytes, std::uint64_t header_bytes);
  Status write_failed(const char* what);

  CFile file_;
  std::string path_;
  UnologHeader header_;
  std::uint32_t payload_bytes_;
  std::uint64_t records_ = 0;
  std::uint64_t bytes_;
};

}  // namespace uno::io
