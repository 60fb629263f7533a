// Nothing computed is lost to a kill -9: `uno run --out OUT` and `uno
// record SOURCE OUT.unolog` are killed at seeded pseudo-random moments and
// what is left is read with the readers `uno eval` and `uno run X.unolog`
// use. OUT itself (an older file) is never touched by a run that did not
// finish; OUT.partial holds only complete, readable records, apart from at
// most the one line or record being written when the kill came.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <random>
#include <string>
#include <thread>

#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include "io/little_endian.hpp"
#include "io/unolog_format.hpp"
#include "io/unolog_reader.hpp"
#include "support/test_data.hpp"
#include "uno/tools/trajectory_io.hpp"

namespace {

namespace fs = std::filesystem;
using uno::test::read_file;
using uno::test::ScratchDir;
using uno::test::write_file;

constexpr const char* kOld = "the old output\n";
constexpr std::uint32_t kSeed = 20261224;
constexpr int kKillsPerCommand = 16;
// Kill moments spread over start-up and the first frames (a synthetic:car
// frame takes ~25 ms to estimate, ~20 ms to record).
constexpr int kMaxKillDelayMs = 700;
// After the first frames, kills come within this (a whole 120-frame run
// takes well over a second).
constexpr int kMaxDelayAfterProgressMs = 100;
constexpr int kFramesAsked = 100000;  // more than synthetic:car has: the run ends with the source

// Starts `uno ARGS` (its output discarded) and kills it with SIGKILL
// delay_ms after `progress` (a file the run writes; empty: at once) first
// holds min_bytes, so that the later kills come after the first frames
// however slow the build (sanitizers, qemu); false if it had ended by itself.
bool run_and_kill(const std::string& args, int delay_ms, const fs::path& progress = {}, std::uintmax_t min_bytes = 0) {
  const std::string command = std::string("exec ") + UNO_CLI_LAUNCHER + uno::test::cli_path() + " " + args +
                              " >/dev/null 2>&1";
  const pid_t pid = fork();
  if (pid == 0) {
    execl("/bin/sh", "sh", "-c", command.c_str(), static_cast<char*>(nullptr));
    _exit(127);
  }
  EXPECT_GT(pid, 0);
  int status = 0;
  const auto give_up = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  std::error_code ec;
  while (!progress.empty() && std::chrono::steady_clock::now() < give_up) {
    if (fs::exists(progress, ec) && fs::file_size(progress, ec) >= min_bytes) break;
    if (waitpid(pid, &status, WNOHANG) == pid) return false;
    std::this_thread::sleep_for(std::chrono::milliseconds(5));
  }
  std::this_thread::sleep_for(std::chrono::milliseconds(delay_ms));
  if (waitpid(pid, &status, WNOHANG) == pid) return false;
  kill(pid, SIGKILL);
  waitpid(pid, &status, 0);
  EXPECT_TRUE(WIFSIGNALED(status) && WTERMSIG(status) == SIGKILL) << status;
  return true;
}

// The complete lines of a trajectory file (an unterminated last line is the
// one being written at the kill), each a valid TUM pose; returns their count.
int check_complete_lines(const fs::path& partial, const fs::path& scratch) {
  std::string text = read_file(partial);
  text.erase(text.find_last_of('\n') == std::string::npos ? 0 : text.find_last_of('\n') + 1);
  if (text.empty()) return 0;
  write_file(scratch, text);
  auto trajectory = uno::read_trajectory(scratch.string(), uno::TrajectoryFormat::kTum);
  EXPECT_TRUE(trajectory.ok()) << (trajectory.ok() ? "" : trajectory.error().message);
  if (!trajectory.ok()) return 0;
  EXPECT_EQ(static_cast<int>(trajectory->size()), static_cast<int>(uno::test::line_count(text)));
  return static_cast<int>(trajectory->size());
}

TEST(Kill, KilledRunLeavesTheOldOutputAndReadablePoses) {
  ScratchDir dir("kill");
  const fs::path out = dir / "t.txt";
  std::mt19937 random(kSeed);
  std::uniform_int_distribution<int> delay_ms(0, kMaxKillDelayMs);
  int poses_recovered = 0;
  for (int kill_index = 0; kill_index < kKillsPerCommand; ++kill_index) {
    SCOPED_TRACE("kill " + std::to_string(kill_index));
    write_file(out, kOld);
    fs::remove(out.string() + ".partial");
    // The second half waits for the first poses (a TUM line is under 100 bytes).
    const bool after_progress = kill_index >= kKillsPerCommand / 2;
    const bool killed = run_and_kill("run synthetic:car --quiet --max-frames " + std::to_string(kFramesAsked) +
                                         " --out " + out.string(),
                                     after_progress ? delay_ms(random) % kMaxDelayAfterProgressMs : delay_ms(random),
                                     after_progress ? fs::path(out.string() + ".partial") : fs::path(), 200);
    ASSERT_TRUE(killed);
    EXPECT_EQ(read_file(out), kOld);
    if (fs::exists(out.string() + ".partial")) {
      poses_recovered += check_complete_lines(out.string() + ".partial", dir / "complete.txt");
    }
  }
  // The second half came after the first frames: poses were there to keep.
  std::printf("%d kills, %d poses recovered\n", kKillsPerCommand, poses_recovered);
  EXPECT_GT(poses_recovered, 0);
}

// Complete records in a log of file_bytes bytes (0 if its header is incomplete).
std::uint64_t complete_records(const std::string& bytes, std::uint64_t frame_bytes) {
  if (bytes.size() < uno::io::kHeaderPreambleBytes) return 0;
  const std::uint32_t header_bytes = uno::io::load_u32_le(reinterpret_cast<const std::uint8_t*>(bytes.data()) +
                                                          uno::io::kHeaderBytesOffset);
  if (bytes.size() < header_bytes) return 0;
  return (bytes.size() - header_bytes) / (uno::io::kRecordOverheadBytes + frame_bytes);
}

// Replays a killed log: every complete record, then either the end or the
// "truncated" error for the record being written at the kill.
std::uint64_t check_killed_log(const fs::path& partial) {
  const std::string bytes = read_file(partial);
  auto reader = uno::io::UnologReader::open(partial.string());
  if (!reader) {
    // Only a log killed while its header was being written may be refused.
    EXPECT_LT(bytes.size(), uno::io::kMaxHeaderBytes) << reader.error().message;
    return 0;
  }
  const auto& intrinsics = (*reader)->header().intrinsics;
  const std::uint64_t expected = complete_records(bytes, static_cast<std::uint64_t>(intrinsics.width) *
                                                             static_cast<std::uint64_t>(intrinsics.height));
  EXPECT_FALSE((*reader)->frame_count().has_value()) << "a killed log was never closed";
  std::uint64_t replayed = 0;
  for (;;) {
    auto frame = (*reader)->next();
    if (!frame) {
      EXPECT_NE(frame.error().message.find("truncated"), std::string::npos) << frame.error().message;
      break;
    }
    if (!frame->has_value()) break;
    EXPECT_EQ((*frame)->index, replayed);
    ++replayed;
  }
  EXPECT_EQ(replayed, expected);
  return replayed;
}

TEST(Kill, KilledRecordLeavesTheOldLogAndAReplayablePartial) {
  ScratchDir dir("kill");
  const fs::path log = dir / "car.unolog";
  std::mt19937 random(kSeed + 1);
  std::uniform_int_distribution<int> delay_ms(0, kMaxKillDelayMs);
  std::uint64_t frames_recovered = 0;
  for (int kill_index = 0; kill_index < kKillsPerCommand; ++kill_index) {
    SCOPED_TRACE("kill " + std::to_string(kill_index));
    write_file(log, kOld);
    fs::remove(log.string() + ".partial");
    // The second half waits for the first records (a 640x480 frame each).
    const bool after_progress = kill_index >= kKillsPerCommand / 2;
    const bool killed = run_and_kill("record synthetic:car " + log.string() + " --quiet --max-frames " +
                                         std::to_string(kFramesAsked),
                                     after_progress ? delay_ms(random) % kMaxDelayAfterProgressMs : delay_ms(random),
                                     after_progress ? fs::path(log.string() + ".partial") : fs::path(),
                                     uno::io::kMaxHeaderBytes + 2 * 640 * 480);
    ASSERT_TRUE(killed);
    EXPECT_EQ(read_file(log), kOld);
    if (fs::exists(log.string() + ".partial")) frames_recovered += check_killed_log(log.string() + ".partial");
  }
  std::printf("%d kills, %llu frames recovered\n", kKillsPerCommand, static_cast<unsigned long long>(frames_recovered));
  EXPECT_GT(frames_recovered, 0u);
}

}  // namespace

// Ctrl-C (SIGINT, as coreutils' timeout sends it) stops the run cleanly:
// the frames read so far are finished, OUT is the complete trajectory of
// them, the summary is printed and the exit code is 130.
TEST(Interrupt, CtrlCEndsTheRunWithItsSummaryAndTheOutput) {
  ScratchDir dir("kill");
  for (const char* threads : {"1", "3"}) {
    SCOPED_TRACE(std::string("--threads ") + threads);
    const fs::path out = dir / (std::string("t") + threads + ".txt");
    write_file(out, kOld);
    const auto r = uno::test::run_uno_interrupted_after_lines(out.string() + ".partial", 5,
                                                              "run synthetic:car --max-frames " +
                                                                  std::to_string(kFramesAsked) + " --threads " +
                                                                  threads + " --out " + out.string());
    EXPECT_EQ(r.exit_code, 130) << r.output;
    const auto counts = uno::test::summary_counts(r.output);
    ASSERT_TRUE(counts.found) << r.output;
    EXPECT_GT(counts.frames, 0u) << r.output;
    EXPECT_LT(counts.frames, static_cast<unsigned long long>(kFramesAsked));
    EXPECT_NE(r.output.find("interrupted after " + std::to_string(counts.frames) + " frames"), std::string::npos)
        << r.output;
    EXPECT_FALSE(fs::exists(out.string() + ".partial"));
    // Every frame processed is in OUT (synthetic:car has a pose for each).
    const std::string text = read_file(out);
    EXPECT_EQ(uno::test::line_count(text), counts.with_pose);
    EXPECT_EQ(counts.with_pose, counts.frames);
    EXPECT_EQ(check_complete_lines(out, dir / "complete.txt"), static_cast<int>(counts.frames));
  }
}
