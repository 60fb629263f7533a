// `uno run` through the staged pipeline: a replay writes the same
// trajectory file (compared by SHA-256) with 1 and 3 threads, run after run;
// the summary reports the pipeline and its latencies; --stats the table.
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include "io/sha256.hpp"
#include "support/test_data.hpp"

namespace uno::test {
namespace {

std::string sha256_hex_of(const std::filesystem::path& path) {
  auto digest = io::sha256_file(path.string());
  EXPECT_TRUE(digest.ok()) << path;
  return digest.ok() ? io::to_hex(*digest) : std::string();
}

TEST(CliPipeline, ReplayTrajectoryHasTheSameSha256WithOneThreeAndFourThreads) {
  ScratchDir dir("cli_pipeline");
  const auto log = dir / "drone.unolog";
  const auto recorded = run_uno("record synthetic:drone " + log.string() + " --max-frames 24 --quiet");
  ASSERT_EQ(recorded.exit_code, 0) << recorded.output;
  std::vector<std::string> digests;
  // 4: the window bundle adjustment on its own back-end thread.
  for (const char* threads : {"1", "3", "4", "1", "3", "4"}) {
    const auto out = dir / ("traj" + std::to_string(digests.size()) + ".txt");
    const auto r = run_uno("run " + log.string() + " --quiet --threads " + threads + " --out " + out.string());
    ASSERT_EQ(r.exit_code, 0) << r.output;
    ASSERT_FALSE(read_file(out).empty()) << "no pose written";
    digests.push_back(sha256_hex_of(out));
  }
  EXPECT_EQ(digests[0], digests[1]) << "--threads 1 vs 3";
  EXPECT_EQ(digests[0], digests[2]) << "--threads 1 vs 4";
  EXPECT_EQ(digests[0], digests[3]) << "run after run, 1 thread";
  EXPECT_EQ(digests[1], digests[4]) << "run after run, 3 threads";
  EXPECT_EQ(digests[2], digests[5]) << "run after run, 4 threads";
}

TEST(CliPipeline, SummaryReportsThreadsDropsAndLatency) {
  const auto r = run_uno("run synthetic:car --max-frames 6 --threads 8");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_NE(r.output.find("frames 6 "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("pipeline: 4 threads (replay), 0 frames dropped; latency ms p50/p99/max:"), std::string::npos)
      << "--threads 8 runs as 4\n" << r.output;
  EXPECT_NE(r.output.find(" vo "), std::string::npos) << r.output;
  EXPECT_NE(r.output.find(" end-to-end "), std::string::npos) << r.output;
  EXPECT_EQ(last_line(r.output).rfind("ATE ", 0), 0u) << "the ATE line stays last\n" << r.output;
}

TEST(CliPipeline, StatsPrintsThePerStageTable) {
  const auto r = run_uno("run synthetic:car --max-frames 4 --quiet --stats");
  ASSERT_EQ(r.exit_code, 0) << r.output;
  EXPECT_EQ(r.output.find("pipeline:"), std::string::npos) << "--quiet keeps the one-line summary out\n" << r.output;
  EXPECT_NE(r.output.find("stage        samples    p50 ms    p90 ms    p99 ms    max ms   mean ms"), std::string::npos)
      << r.output;
  EXPECT_NE(r.output.find("\nvo                 4 "), std::string::npos) << r.output;
}

TEST(CliPipeline, RealtimeFailsSoftAndChangesNoPose) {
  // Whether SCHED_FIFO is permitted depends on the machine (root, rlimits,
  // container): either way the run succeeds and writes the same poses. At
  // 4 threads the back-end thread is set up too: where the VO stage's
  // priority is refused, the back-end's is refused alike and said so.
  ScratchDir dir("cli_pipeline");
  for (const char* threads : {"3", "4"}) {
    const std::string args = std::string("run synthetic:car --max-frames 8 --quiet --threads ") + threads;
    const auto plain = run_uno(args + " --out " + (dir / "a.txt").string());
    ASSERT_EQ(plain.exit_code, 0) << plain.output;
    const auto rt = run_uno(args + " --realtime --out " + (dir / "b.txt").string());
    ASSERT_EQ(rt.exit_code, 0) << rt.output;
    EXPECT_EQ(read_file(dir / "a.txt"), read_file(dir / "b.txt")) << "threads " << threads;
    EXPECT_EQ(last_line(rt.output).rfind("ATE ", 0), 0u) << rt.output;
    const bool vo_refused = rt.output.find("SCHED_FIFO priority for the vo stage not applied") != std::string::npos;
    const bool backend_refused = rt.output.find("SCHED_FIFO priority for the back-end stage not applied") != std::string::npos;
    EXPECT_EQ(backend_refused, vo_refused && std::string(threads) == "4") << rt.output;
  }
}

}  // namespace
}  // namespace uno::test
