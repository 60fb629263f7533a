// Damaged logs: a file that is not a log, or a log of a newer version, is
// refused at open naming the file; a truncated or corrupt record is
// reported by index and byte offset after every intact record before it
// has been delivered.
#include <cstdint>
#include <string>

#include <gtest/gtest.h>

#include "io/crc32.hpp"
#include "io/little_endian.hpp"
#include "io/unolog_format.hpp"
#include "io/unolog_reader.hpp"
#include "support/test_data.hpp"
#include "unolog_test_util.hpp"

namespace uno::io {
namespace {

constexpr int kFrames = 10;

struct ReadOutcome {
  int frames = 0;  // delivered before the end or the error
  std::optional<Error> error;
};

ReadOutcome read_all(const std::filesystem::path& path) {
  ReadOutcome outcome;
  auto reader = UnologReader::open(path.string());
  if (!reader) {
    outcome.error = reader.error();
    return outcome;
  }
  while (true) {
    auto frame = (*reader)->next();
    if (!frame) {
      outcome.error = frame.error();
      // Sticky: asking again gives the same error, not the next record.
      auto again = (*reader)->next();
      EXPECT_FALSE(again.ok());
      if (!again.ok()) {
        EXPECT_EQ(again.error().message, frame.error().message);
      }
      return outcome;
    }
    if (!frame->has_value()) return outcome;
    // Every delivered frame is intact.
    const auto i = static_cast<std::uint64_t>(outcome.frames);
    EXPECT_EQ((*frame)->index, test::frame_index(i));
    EXPECT_EQ((*frame)->image.at(3, 2), test::frame_pixel(i, 3, 2));
    ++outcome.frames;
  }
}

class UnologDamage : public ::testing::Test {
 protected:
  void SetUp() override {
    test::write_test_log(path_, camera_, kFrames);
    bytes_ = test::read_bytes(path_);
    header_bytes_ = load_u32_le(bytes_.data() + kHeaderBytesOffset);
  }
  std::size_t record_bytes() const {
    return kRecordOverheadBytes + static_cast<std::size_t>(camera_.width() * camera_.height());
  }
  std::size_t record_offset(int record) const {
    return header_bytes_ + static_cast<std::size_t>(record) * record_bytes();
  }
  // Gives a record another time, its CRC recomputed: the log stays intact.
  void set_time(int record, TimeNs t_ns) {
    std::uint8_t* bytes = bytes_.data() + record_offset(record);
    store_i64_le(bytes + kRecordTimeOffset, t_ns);
    const std::size_t crc_offset = record_bytes() - kCrcBytes;
    store_u32_le(bytes + crc_offset, crc32(bytes, crc_offset));
  }
  std::string where(int record) const {
    return "record " + std::to_string(record) + " at byte " + std::to_string(record_offset(record)) + ": ";
  }
  void expect_error(const ReadOutcome& outcome, const std::string& what) const {
    ASSERT_TRUE(outcome.error.has_value()) << "no error reported";
    EXPECT_EQ(outcome.error->code, ErrorCode::kInput);
    EXPECT_NE(outcome.error->message.find(path_.string()), std::string::npos) << outcome.error->message;
    EXPECT_NE(outcome.error->message.find(what), std::string::npos)
        << "message '" << outcome.error->message << "' does not say '" << what << "'";
  }

  Camera camera_ = test::small_radtan_camera();
  test::ScratchDir dir_{"unolog"};
  std::filesystem::path path_ = dir_ / "log.unolog";
  std::vector<std::uint8_t> bytes_;
  std::size_t header_bytes_ = 0;
};

TEST_F(UnologDamage, IntactLogReadsCompletely) {
  const ReadOutcome outcome = read_all(path_);
  EXPECT_FALSE(outcome.error.has_value()) << outcome.error->message;
  EXPECT_EQ(outcome.frames, kFrames);
  EXPECT_EQ(bytes_.size(), record_offset(kFrames));
}

TEST_F(UnologDamage, TruncatedInsideARecord) {
  bytes_.resize(record_offset(7) + 100);
  test::write_bytes(path_, bytes_);
  const ReadOutcome outcome = read_all(path_);
  EXPECT_EQ(outcome.frames, 7);
  expect_error(outcome, where(7) + "truncated");
}

TEST_F(UnologDamage, TruncatedAtARecordBoundaryOfAClosedLog) {
  // The header's count tells a cut at a boundary from the end.
  bytes_.resize(record_offset(6));
  test::write_bytes(path_, bytes_);
  const ReadOutcome outcome = read_all(path_);
  EXPECT_EQ(outcome.frames, 6);
  expect_error(outcome, where(6) + "truncated");
}

TEST_F(UnologDamage, FlippedPayloadByte) {
  bytes_[record_offset(4) + kRecordHeaderBytes + 123] ^= 0x01;
  test::write_bytes(path_, bytes_);
  const ReadOutcome outcome = read_all(path_);
  EXPECT_EQ(outcome.frames, 4);
  expect_error(outcome, where(4) + "CRC mismatch");
}

TEST_F(UnologDamage, FlippedRecordHeaderAndCrcBytes) {
  for (const std::size_t offset :
       {std::size_t{0}, kRecordPayloadSizeOffset, kRecordFrameIndexOffset + 7, kRecordTimeOffset, record_bytes() - 1}) {
    std::vector<std::uint8_t> damaged = bytes_;
    damaged[record_offset(2) + offset] ^= 0x80;
    test::write_bytes(path_, damaged);
    const ReadOutcome outcome = read_all(path_);
    EXPECT_EQ(outcome.frames, 2) << "byte " << offset;
    expect_error(outcome, where(2) + "CRC mismatch");
  }
}

TEST_F(UnologDamage, FirstRecordDamaged) {
  bytes_[record_offset(0) + kRecordHeaderBytes] ^= 0xFF;
  test::write_bytes(path_, bytes_);
  const ReadOutcome outcome = read_all(path_);
  EXPECT_EQ(outcome.frames, 0);
  expect_error(outcome, where(0) + "CRC mismatch");
}

TEST_F(UnologDamage, DataAfterTheLastRecord) {
  bytes_.push_back(0);
  test::write_bytes(path_, bytes_);
  const ReadOutcome outcome = read_all(path_);
  EXPECT_EQ(outcome.frames, kFrames);
  expect_error(outcome, where(kFrames) + "unexpected data");
}

// As in a dataset's times file, times must strictly increase.
TEST_F(UnologDamage, RepeatedTime) {
  set_time(5, test::frame_time(4));
  test::write_bytes(path_, bytes_);
  const ReadOutcome outcome = read_all(path_);
  EXPECT_EQ(outcome.frames, 5);
  expect_error(outcome, where(5) + "time -4.466666731 s does not come after the previous record's -4.466666731 s");
}

TEST_F(UnologDamage, DecreasingTime) {
  set_time(3, test::frame_time(1));
  test::write_bytes(path_, bytes_);
  const ReadOutcome outcome = read_all(path_);
  EXPECT_EQ(outcome.frames, 3);
  expect_error(outcome, where(3) + "time -4.966666786 s does not come after the previous record's -4.866666775 s");
  expect_error(outcome, "(times must strictly increase)");
}

TEST_F(UnologDamage, AllZeroTimes) {
  for (int record = 0; record < kFrames; ++record) set_time(record, 0);
  test::write_bytes(path_, bytes_);
  const ReadOutcome outcome = read_all(path_);
  EXPECT_EQ(outcome.frames, 1);
  expect_error(outcome, where(1) + "time 0.000000000 s does not come after the previous record's 0.000000000 s");
}

TEST_F(UnologDamage, NotALog) {
  test::write_bytes(path_,
                    {'P', '5', '\n', '3', '2', ' ', '2', '4', '\n', '2', '5', '5', '\n', 0, 1, 2, 3, 4, 5, 6, 7, 8});
  const ReadOutcome outcome = read_all(path_);
  EXPECT_EQ(outcome.frames, 0);
  expect_error(outcome, "not a uno replay log");
  test::write_bytes(path_, {});
  expect_error(read_all(path_), "not a uno replay log");
  EXPECT_FALSE(looks_like_unolog(path_.string()));
}

TEST_F(UnologDamage, NewerFormatVersion) {
  store_u32_le(bytes_.data() + kHeaderVersionOffset, kUnologFormatVersion + 1);
  test::write_bytes(path_, bytes_);
  const ReadOutcome outcome = read_all(path_);
  expect_error(outcome, "format version " + std::to_string(kUnologFormatVersion + 1) + " is newer");
  EXPECT_TRUE(looks_like_unolog(path_.string()));
}

TEST_F(UnologDamage, DamagedHeader) {
  bytes_[kHeaderIntrinsicsOffset + 3] ^= 0x10;  // inside fx
  test::write_bytes(path_, bytes_);
  expect_error(read_all(path_), "header CRC mismatch");
}

TEST_F(UnologDamage, TruncatedHeader) {
  bytes_.resize(60);
  test::write_bytes(path_, bytes_);
  expect_error(read_all(path_), "header truncated");
  bytes_.resize(10);
  test::write_bytes(path_, bytes_);
  expect_error(read_all(path_), "header truncated");
}

TEST_F(UnologDamage, AbsurdHeaderSize) {
  store_u32_le(bytes_.data() + kHeaderBytesOffset, 0x7FFFFFFFu);
  test::write_bytes(path_, bytes_);
  expect_error(read_all(path_), "header size");
}

TEST_F(UnologDamage, MissingFile) {
  const ReadOutcome outcome = read_all(dir_ / "absent.unolog");
  ASSERT_TRUE(outcome.error.has_value());
  EXPECT_EQ(outcome.error->code, ErrorCode::kInput);
  EXPECT_NE(outcome.error->message.find("absent.unolog"), std::string::npos);
}

}  // namespace
}  // namespace uno::io
