// UnologReader: a replay log (.unolog, layout in io/unolog_format.hpp) as a
// replay-mode FrameSource.
//
// open() reads and checks the header and allocates the one record buffer
// (record header + pixels + CRC); next() reads each record into it with a
// single fread and hands out a view of its pixels, so replaying allocates
// nothing per frame. Frames keep the index and time they were recorded
// with: a replay feeds the pipeline exactly what the recording saw.
//
// Damage is reported, never skipped: every intact record before a
// truncated or corrupt one is delivered, then next() returns kInput
// "PATH: record N at byte B: CRC mismatch | truncated | ...", and keeps
// returning it. A record whose time does not come after the previous one's
// (a repeated, decreasing or all-zero clock) is damage too, as in a
// dataset's times file.
#pragma once

#include <cstdint>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "io/c_file.hpp"
#include "io/unolog_header.hpp"
#include "uno/camera/camera.hpp"
#include "uno/frame_source.hpp"
#include "uno/result.hpp"

namespace uno::io {

// True if the file at path starts with the replay log magic.
bool looks_like_unolog(const std::string& path);

class UnologReader final : public FrameSource {
 public:
  // Errors (kInput, naming the file): not a log, a newer format version,
  // a damaged header, an invalid camera.
  static Result<std::unique_ptr<UnologReader>> open(const std::string& path);

  // Replaces the recorded calibration (`uno run X.unolog --calib FILE`);
  // the camera must have the log's image size (else kInput).
  Status use_calibration(const Camera& camera);

  const UnologHeader& header() const { return header_; }

  SourceMode mode() const override { return SourceMode::kReplay; }
  const Camera& camera() const override { return camera_; }
  std::string describe() const override;
  // The header's count; nullopt for a log whose writer did not close it.
  std::optional<std::uint64_t> frame_count() const override;
  Result<std::optional<Frame>> next() override;

 private:
  UnologReader(CFile file, std::string path, UnologHeader header, const Camera& camera);
  Error record_error(const std::string& what);

  CFile file_;
  std::string path_;
  UnologHeader header_;
  Camera camera_;
  std::vector<std::uint8_t> record_;  // one record, sized at open
  std::uint64_t next_record_ = 0;
  std::uint64_t next_offset_ = 0;        // byte offset of record next_record_
  std::optional<TimeNs> previous_t_ns_;  // of the last record delivered
  std::optional<Error> failure_;         // sticky once a record is bad
};

}  // namespace uno::io
