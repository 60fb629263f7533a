// `uno record` and replaying its logs with `uno run`: a replay gives the
// same trajectory file, byte for byte, as running the source itself, and
// a damaged log keeps the trajectory of every intact frame before the
// damage and exits 3 naming the bad record.
#include <sys/stat.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include "support/synthetic_config.hpp"
#include "support/test_data.hpp"
#include "uno/tools/synthetic.hpp"

namespace uno::test {
namespace {

// Header size and record size of a log, from its bytes (layout in
// src/io/unolog_format.hpp), so that tests can aim at a record.
struct LogGeometry {
  std::uint64_t header_bytes = 0;
  std::uint64_t record_bytes = 0;
  std::uint64_t record_offset(int record) const { return header_bytes + static_cast<std::uint64_t>(record) * record_bytes; }
};

std::uint32_t le32(const std::string& bytes, std::size_t offset) {
  std::uint32_t v = 0;
  for (int i = 0; i < 4; ++i) v |= static_cast<std::uint32_t>(static_cast<unsigned char>(bytes[offset + i])) << (8 * i);
  return v;
}

LogGeometry geometry_of(const std::string& bytes) {
  LogGeometry g;
  g.header_bytes = le32(bytes, 12);
  g.record_bytes = 28 + static_cast<std::uint64_t>(le32(bytes, 24)) * le32(bytes, 28);  // gray8
  return g;
}

// CRC-32/IEEE (the log's checksum), bit by bit: the tests rewrite headers.
std::uint32_t crc32_of(const std::string& bytes, std::size_t length) {
  std::uint32_t crc = 0xFFFFFFFFu;
  for (std::size_t i = 0; i < length; ++i) {
    crc ^= static_cast<unsigned char>(bytes[i]);
    for (int bit = 0; bit < 8; ++bit) crc = (crc >> 1) ^ (0xEDB88320u & (0u - (crc & 1u)));
  }
  return ~crc;
}

void put_le(std::string& bytes, std::size_t offset, std::uint64_t value, int size) {
  for (int i = 0; i < size; ++i) bytes[offset + i] = static_cast<char>((value >> (8 * i)) & 0xFF);
}

// The log with its header's frame_count (offset 104) replaced, CRC fixed.
std::string with_frame_count(std::string bytes, std::uint64_t frame_count) {
  put_le(bytes, 104, frame_count, 8);
  const std::size_t crc_offset = 116 + le32(bytes, 112);
  put_le(bytes, crc_offset, crc32_of(bytes, crc_offset), 4);
  return bytes;
}

int count_lines(const std::string& text) {
  int lines = 0;
  for (char c : text) lines += c == '\n' ? 1 : 0;
  return lines;
}

void record(const std::string& args) {
  const auto r = run_uno("record " + args);
  ASSERT_EQ(r.exit_code, 0) << r.output;
  ASSERT_NE(r.output.find("recorded "), std::string::npos) << r.output;
}

TEST(CliRecord, ReplayOfASyntheticRecordingMatchesTheDirectRun) {
  ScratchDir dir("cli_record");
  const auto log = dir / "drone.unolog";
  record("synthetic:drone " + log.string() + " --max-frames 20 --quiet");
  const auto replayed = run_uno("run " + log.string() + " --quiet --out " + (dir / "A.txt").string());
  ASSERT_EQ(replayed.exit_code, 0) << replayed.output;
  EXPECT_NE(replayed.output.find("frames 20 "), std::string::npos) << replayed.output;
  const auto direct = run_uno("run synthetic:drone --max-frames 20 --quiet --out " + (dir / "B.txt").string());
  ASSERT_EQ(direct.exit_code, 0) << direct.output;
  const std::string a = read_file(dir / "A.txt");
  EXPECT_GT(count_lines(a), 0);
  EXPECT_EQ(a, read_file(dir / "B.txt"));
}

TEST(CliRecord, WithoutASourceRecordsTheBuiltInSequence) {
  ScratchDir dir("cli_record");
  const auto log = dir / "default.unolog";
  const auto r = run_uno("record " + log.string() + " --max-frames 2");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("recorded 2 frames (640x480 gray8)"), std::string::npos) << r.output;
  const auto replay = run_uno("run " + log.string());
  ASSERT_EQ(replay.exit_code, 0) << replay.output;
  EXPECT_NE(replay.output.find("(recorded from synthetic car"), std::string::npos) << replay.output;
}

TEST(CliRecord, ReplayIsByteIdenticalAcrossRunsAndThreadCounts) {
  ScratchDir dir("cli_record");
  const auto log = dir / "car.unolog";
  record("synthetic:car " + log.string() + " --max-frames 15 --quiet");
  std::vector<std::string> trajectories;
  for (const char* threads : {"1", "1", "2"}) {
    const auto out = dir / (std::string("t") + std::to_string(trajectories.size()) + ".txt");
    const auto r = run_uno("run " + log.string() + " --quiet --threads " + threads + " --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    trajectories.push_back(read_file(out));
  }
  EXPECT_GT(count_lines(trajectories[0]), 0);
  EXPECT_EQ(trajectories[0], trajectories[1]) << "run after run";
  EXPECT_EQ(trajectories[0], trajectories[2]) << "--threads 1 vs 2";
}

TEST(CliRecord, ReplayOfAReplayLogIsTheSameLog) {
  // Recording a log again (e.g. to cut it with --max-frames) keeps the
  // frames exactly; only the header's description says where they came from.
  ScratchDir dir("cli_record");
  record("synthetic:handheld " + (dir / "a.unolog").string() + " --max-frames 6 --quiet");
  record((dir / "a.unolog").string() + " " + (dir / "b.unolog").string() + " --max-frames 4 --quiet");
  const std::string a = read_file(dir / "a.unolog");
  const std::string b = read_file(dir / "b.unolog");
  const LogGeometry ga = geometry_of(a);
  const LogGeometry gb = geometry_of(b);
  ASSERT_EQ(b.size(), gb.record_offset(4));
  EXPECT_EQ(a.substr(ga.header_bytes, 4 * ga.record_bytes), b.substr(gb.header_bytes));
  EXPECT_NE(b.find(std::string("replay log: ") + (dir / "a.unolog").string()), std::string::npos);
}

TEST(CliRecord, TruncatedLogKeepsThePartialTrajectoryAndExitsThree) {
  ScratchDir dir("cli_record");
  const auto log = dir / "drone.unolog";
  record("synthetic:drone " + log.string() + " --max-frames 20 --quiet");
  const auto full = run_uno("run " + log.string() + " --quiet --out " + (dir / "full.txt").string());
  ASSERT_EQ(full.exit_code, 0) << full.output;

  std::string bytes = read_file(log);
  const LogGeometry g = geometry_of(bytes);
  bytes.resize(g.record_offset(15) + 1000);
  write_file(log, bytes);
  const auto cut = run_uno("run " + log.string() + " --quiet --out " + (dir / "cut.txt").string());
  EXPECT_EQ(cut.exit_code, 3) << cut.output;
  EXPECT_NE(cut.output.find("frames 15 "), std::string::npos) << cut.output;
  const std::string where = log.string() + ": record 15 at byte " + std::to_string(g.record_offset(15)) + ": truncated";
  EXPECT_NE(cut.output.find(where), std::string::npos) << cut.output;

  // The 15 intact frames' poses are all there, and each is the pose the
  // complete log gave that frame: nothing before the damage is lost.
  const std::string partial = read_file(dir / "cut.txt");
  const std::string complete = read_file(dir / "full.txt");
  EXPECT_EQ(count_lines(partial), 15) << partial;
  EXPECT_EQ(complete.compare(0, partial.size(), partial), 0) << "partial:\n" << partial << "complete:\n" << complete;
}

// Issue 28: a log cut short (frame count unknown) or claiming 1e15 frames,
// with a huge --max-frames, aborted on an allocation of that many poses.
// Memory must not follow a count the user or the file claims.
TEST(CliRecord, AClaimedFrameCountSizesNoMemory) {
  ScratchDir dir("cli_record");
  const auto log = dir / "drone.unolog";
  record("synthetic:drone " + log.string() + " --max-frames 12 --quiet");
  const auto full = run_uno("run " + log.string() + " --quiet --out " + (dir / "full.txt").string());
  ASSERT_EQ(full.exit_code, 0) << full.output;
  const std::string bytes = read_file(log);

  const auto unknown = dir / "unknown.unolog";
  write_file(unknown, with_frame_count(bytes, ~std::uint64_t{0}));
  for (const char* extra : {"--max-frames 1000000000", "--realtime --max-frames 10000000000"}) {
    SCOPED_TRACE(extra);
    const auto r = run_uno("run " + unknown.string() + " --quiet " + extra + " --out " + (dir / "u.txt").string());
    EXPECT_EQ(r.exit_code, 0) << r.output;
    EXPECT_NE(r.output.find("frames 12 "), std::string::npos) << r.output;
    EXPECT_EQ(read_file(dir / "u.txt"), read_file(dir / "full.txt"));
  }

  const auto huge = dir / "huge.unolog";
  write_file(huge, with_frame_count(bytes, 1'000'000'000'000'000));
  const auto r = run_uno("run " + huge.string() + " --quiet --max-frames 1000000000 --out " + (dir / "h.txt").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("record 12 at byte"), std::string::npos) << r.output;
  EXPECT_EQ(read_file(dir / "h.txt"), read_file(dir / "full.txt"));
}

TEST(CliRecord, CorruptRecordExitsThreeNamingIt) {
  ScratchDir dir("cli_record");
  const auto log = dir / "car.unolog";
  record("synthetic:car " + log.string() + " --max-frames 8 --quiet");
  std::string bytes = read_file(log);
  const LogGeometry g = geometry_of(bytes);
  bytes[g.record_offset(5) + 5000] ^= 0x04;
  write_file(log, bytes);
  const auto r = run_uno("run " + log.string() + " --quiet --out " + (dir / "t.txt").string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("record 5 at byte " + std::to_string(g.record_offset(5)) + ": CRC mismatch"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("frames 5 "), std::string::npos) << r.output;
}

TEST(CliRecord, NotALogOrANewerLogExitsThreeNamingTheFile) {
  ScratchDir dir("cli_record");
  const auto fake = dir / "fake.unolog";
  write_file(fake, "this is not a replay log\n");
  const auto r = run_uno("run " + fake.string());
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find(fake.string() + ": not a uno replay log"), std::string::npos) << r.output;

  const auto log = dir / "newer.unolog";
  record("synthetic:car " + log.string() + " --max-frames 1 --quiet");
  std::string bytes = read_file(log);
  bytes[8] = 99;  // format_version
  write_file(log, bytes);
  const auto newer = run_uno("run " + log.string());
  EXPECT_EQ(newer.exit_code, 3) << newer.output;
  EXPECT_NE(newer.output.find(log.string() + ": format version 99 is newer"), std::string::npos) << newer.output;
}

TEST(CliRecord, LogIsFoundByItsMagicWhateverItsName) {
  ScratchDir dir("cli_record");
  record("synthetic:car " + (dir / "a.unolog").string() + " --max-frames 3 --quiet");
  std::filesystem::rename(dir / "a.unolog", dir / "renamed.bin");
  const auto r = run_uno("run " + (dir / "renamed.bin").string() + " --quiet");
  EXPECT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("frames 3 "), std::string::npos) << r.output;
}

// Issue 28: `cat x.unolog | uno run /dev/stdin` said "not a uno replay
// log": sniffing the magic consumed the pipe's first bytes. The reader
// reads front to back, so a pipe or FIFO replays like the file.
TEST(CliRecord, APipedLogReplaysLikeTheFile) {
  ScratchDir dir("cli_record");
  const auto log = dir / "car.unolog";
  record("synthetic:car " + log.string() + " --max-frames 12 --quiet");
  const auto from_file = run_uno("run " + log.string() + " --quiet --out " + (dir / "file.txt").string());
  ASSERT_EQ(from_file.exit_code, 0) << from_file.output;
  const auto piped = run_shell("cat " + log.string() + " | " + UNO_CLI_LAUNCHER + cli_path() +
                               " run /dev/stdin --quiet --out " + (dir / "pipe.txt").string());
  ASSERT_EQ(piped.exit_code, 0) << piped.output;
  EXPECT_EQ(read_file(dir / "pipe.txt"), read_file(dir / "file.txt"));
  ASSERT_EQ(mkfifo((dir / "fifo").c_str(), 0600), 0);
  const auto fifo = run_shell("cat " + log.string() + " > " + (dir / "fifo").string() + " & " + UNO_CLI_LAUNCHER +
                              cli_path() + " run " + (dir / "fifo").string() + " --quiet --out " +
                              (dir / "fifo.txt").string() + "; r=$?; wait; exit $r");
  ASSERT_EQ(fifo.exit_code, 0) << fifo.output;
  EXPECT_EQ(read_file(dir / "fifo.txt"), read_file(dir / "file.txt"));
  // Anything else on a pipe is refused saying what a pipe may carry.
  const auto junk = run_shell("echo hello | " + std::string(UNO_CLI_LAUNCHER) + cli_path() + " run /dev/stdin");
  EXPECT_EQ(junk.exit_code, 3) << junk.output;
  EXPECT_NE(junk.output.find("not a uno replay log"), std::string::npos) << junk.output;
  EXPECT_NE(junk.output.find("a pipe carries a replay log only"), std::string::npos) << junk.output;
}

TEST(CliRecord, UsageErrorsExitTwo) {
  ScratchDir dir("cli_record");
  EXPECT_EQ(run_uno("record").exit_code, 2);
  const auto no_extension = run_uno("record synthetic:car " + (dir / "out.txt").string());
  EXPECT_EQ(no_extension.exit_code, 2);
  EXPECT_NE(no_extension.output.find(".unolog"), std::string::npos) << no_extension.output;
  EXPECT_FALSE(std::filesystem::exists(dir / "out.txt"));
  EXPECT_EQ(run_uno("record a b " + (dir / "c.unolog").string()).exit_code, 2);
  EXPECT_EQ(run_uno("record synthetic:car " + (dir / "x.unolog").string() + " --max-frames lots").exit_code, 2);
  EXPECT_EQ(run_uno("record synthetic:car " + (dir / "x.unolog").string() + " --out y").exit_code, 2);
  EXPECT_EQ(run_uno("record /no/such/folder " + (dir / "x.unolog").string()).exit_code, 3);
  record("synthetic:car " + (dir / "same.unolog").string() + " --max-frames 1 --quiet");
  EXPECT_EQ(run_uno("record " + (dir / "same.unolog").string() + " " + (dir / "same.unolog").string()).exit_code, 2);
}

TEST(CliRecord, SourceErrorKeepsTheFramesRecordedBeforeIt) {
  ScratchDir dir("cli_record");
  const SyntheticConfig config = synthetic_config(MotionProfile::kDrone, 6, 160, 120);
  ASSERT_TRUE(write_synthetic_dataset(config, (dir / "seq").string()).ok());
  write_file(dir / "seq" / "images" / "000003.png", "not a png");
  const auto log = dir / "seq.unolog";
  const auto r = run_uno("record " + (dir / "seq").string() + " " + log.string() + " --quiet");
  EXPECT_EQ(r.exit_code, 3) << r.output;
  EXPECT_NE(r.output.find("frame 3"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("recorded 3 frames"), std::string::npos) << r.output;
  const auto replay = run_uno("run " + log.string() + " --quiet");
  EXPECT_EQ(replay.exit_code, 0) << replay.output;
  EXPECT_NE(replay.output.find("frames 3 "), std::string::npos) << replay.output;
}

TEST(CliRecord, CalibrationOverrideMustFitTheLog) {
  ScratchDir dir("cli_record");
  const auto log = dir / "car.unolog";
  record("synthetic:car " + log.string() + " --max-frames 3 --quiet");
  write_file(dir / "calib.txt", "400 400 319.5 239.5\n640 480\n");
  const auto fits = run_uno("run " + log.string() + " --calib " + (dir / "calib.txt").string());
  EXPECT_EQ(fits.exit_code, 0) << fits.output;
  EXPECT_NE(fits.output.find("fx=400"), std::string::npos) << fits.output;
  write_file(dir / "small.txt", "400 400 159.5 119.5\n320 240\n");
  const auto wrong = run_uno("run " + log.string() + " --calib " + (dir / "small.txt").string());
  EXPECT_EQ(wrong.exit_code, 3) << wrong.output;
}

TEST(CliRecord, KittiClipRecordAndReplay) {
  UNO_REQUIRE_SEQUENCE(seq, "kitti06_0000_0050");
  ScratchDir dir("cli_record");
  const auto log = dir / "kitti06.unolog";
  record(seq.string() + " " + log.string() + " --max-frames 25 --quiet");
  const auto replayed = run_uno("run " + log.string() + " --quiet --out " + (dir / "A.txt").string());
  ASSERT_EQ(replayed.exit_code, 0) << replayed.output;
  const auto direct = run_uno("run " + seq.string() + " --quiet --max-frames 25 --out " + (dir / "B.txt").string());
  ASSERT_EQ(direct.exit_code, 0) << direct.output;
  const std::string a = read_file(dir / "A.txt");
  EXPECT_EQ(count_lines(a), 25);
  EXPECT_EQ(a, read_file(dir / "B.txt"));
}

}  // namespace
}  // namespace uno::test
