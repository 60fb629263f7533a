// What CI replays must be what the board computes: `uno record` then `uno
// run LOG --out T.txt`, and T.txt's SHA-256 against a pinned value that is
// the same on every architecture (toolchains/README.md, "Same bits on every
// architecture"). A mismatch on one architecture only is
// a determinism bug, not a value to re-pin; a mismatch everywhere after a
// deliberate change to the estimator is re-pinned in that commit, saying why.
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli/record_command.hpp"
#include "cli/run_command.hpp"
#include "io/sha256.hpp"
#include "support/in_process_cli.hpp"
#include "support/test_data.hpp"

namespace uno::test {
namespace {

// Records SOURCE (first max_frames frames), replays the log, returns the
// trajectory file's SHA-256 in hex.
std::string replay_digest(const std::string& source, int max_frames) {
  ScratchDir dir("golden");
  const std::string log = (dir / "replay.unolog").string();
  const std::string trajectory = (dir / "trajectory.txt").string();
  const std::string frames = std::to_string(max_frames);
  EXPECT_EQ(run_cli(cli::record_command, {"record", source, log, "--max-frames", frames, "--quiet"}), 0);
  EXPECT_EQ(run_cli(cli::run_command, {"run", log, "--out", trajectory, "--quiet"}), 0);
  auto digest = io::sha256_file(trajectory);
  EXPECT_TRUE(digest.ok()) << digest.error().message;
  return digest.ok() ? io::to_hex(*digest) : std::string();
}

TEST(GoldenReplay, SyntheticDrone) {
  EXPECT_EQ(replay_digest("synthetic:drone", 60), "95d15eca908e544292d7501ee6912511b3958c023794da186eb8b147236cde5e");
}

TEST(GoldenReplay, Kitti06) {
  UNO_REQUIRE_SEQUENCE(seq, "kitti06_0000_0050");
  EXPECT_EQ(replay_digest(seq.string(), 51), "1c24de94981550d48dc5c80bb706c5a2389a6fb2a98dd9692e827db0094fdcb4");
}

}  // namespace
}  // namespace uno::test
