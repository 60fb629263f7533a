// Issue #5's "zero calls to malloc/new anywhere in the process per frame":
// `uno run LOG --out T.txt` (replay reading, pipeline, front-end, window BA,
// trajectory writing) on a 30-frame and a 120-frame recording of the same
// sequence must make exactly the same number of malloc-family calls, so the
// 90 frames in between made none. Every allocation of the process counts
// (support/malloc_counter interposes malloc itself, so libstdc++, libc and
// stdio are seen too). The two runs use paths of equal length: a path is a
// std::string, and one character more can cost an allocation. A warm-up run
// comes first, so that once-per-process costs are not counted. The same
// holds with a model on (a constructed one: encoder, gate and experts run
// every frame) and with `--mavlink` on.
#include <cstdio>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli/live_view_client.hpp"
#include "cli/record_command.hpp"
#include "cli/run_command.hpp"
#include "support/constructed_model.hpp"
#include "support/in_process_cli.hpp"
#include "support/loopback_udp.hpp"
#include "support/malloc_counter.hpp"
#include "support/test_data.hpp"

namespace uno::test {
namespace {

// malloc-family calls of one whole `uno run` of log into trajectory.
std::uint64_t mallocs_of_run(const std::string& log, const std::string& trajectory, int threads,
                             const std::string& model = "") {
  std::vector<std::string> args = {"run", log, "--out", trajectory, "--threads", std::to_string(threads), "--quiet"};
  if (!model.empty()) args.insert(args.end(), {"--model", model});
  const std::uint64_t before = support::malloc_count();
  support::set_malloc_counting(true);
  const int rc = run_cli(cli::run_command, args);
  support::set_malloc_counting(false);
  EXPECT_EQ(rc, 0);
  return support::malloc_count() - before;
}

class WholeProcessAllocation : public ::testing::TestWithParam<int> {};

TEST_P(WholeProcessAllocation, LongerReplayMakesNoMoreHeapCalls) {
  if (!support::malloc_counter_active()) GTEST_SKIP() << "malloc is owned by the sanitizer runtime";
  ScratchDir dir("alloc");
  const std::string short_log = (dir / "f030.unolog").string(), long_log = (dir / "f120.unolog").string();
  ASSERT_EQ(run_cli(cli::record_command, {"record", "synthetic:drone", short_log, "--max-frames", "30", "--quiet"}), 0);
  ASSERT_EQ(run_cli(cli::record_command, {"record", "synthetic:drone", long_log, "--max-frames", "120", "--quiet"}), 0);
  const int threads = GetParam();
  // Warm-up: what a process pays once (the first stage threads' start-up,
  // stdio buffers) is not a per-frame cost.
  mallocs_of_run(short_log, (dir / "t000.txt").string(), threads);
  const std::uint64_t short_run = mallocs_of_run(short_log, (dir / "t030.txt").string(), threads);
  const std::uint64_t long_run = mallocs_of_run(long_log, (dir / "t120.txt").string(), threads);
  EXPECT_GT(short_run, 0u) << "the counter saw no start-up allocation: it is not counting";
  EXPECT_EQ(long_run, short_run) << (long_run - short_run) << " heap calls in frames 30..119";
}

TEST(WholeProcessAllocationWithModel, LongerReplayMakesNoMoreHeapCalls) {
  if (!support::malloc_counter_active()) GTEST_SKIP() << "malloc is owned by the sanitizer runtime";
  ScratchDir dir("alloc_model");
  const std::string short_log = (dir / "f030.unolog").string(), long_log = (dir / "f090.unolog").string();
  ASSERT_EQ(run_cli(cli::record_command, {"record", "synthetic:drone", short_log, "--max-frames", "30", "--quiet"}), 0);
  ASSERT_EQ(run_cli(cli::record_command, {"record", "synthetic:drone", long_log, "--max-frames", "90", "--quiet"}), 0);
  const std::string model = (dir / "constructed.unomodel").string();
  {
    const auto bytes = nn::test::ConstructedModel().bytes();
    std::ofstream(model, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }
  mallocs_of_run(short_log, (dir / "t000.txt").string(), 4, model);
  const std::uint64_t short_run = mallocs_of_run(short_log, (dir / "t030.txt").string(), 4, model);
  const std::uint64_t long_run = mallocs_of_run(long_log, (dir / "t090.txt").string(), 4, model);
  EXPECT_GT(short_run, 0u);
  EXPECT_EQ(long_run, short_run) << (long_run - short_run) << " heap calls in frames 30..89";
}

INSTANTIATE_TEST_SUITE_P(Threads, WholeProcessAllocation, ::testing::Values(1, 3, 4));

// The same with `--mavlink`, `--foxglove` and an MCAP output on (issue
// #29): the scale stage, the queues to both sender threads, the ODOMETRY
// encoding, the UDP sends, the MCAP chunks and, with a client connected and
// subscribed to every channel (live_view_client.hpp, --foxglove-wait), the
// live view's frame copies, images, features, texts and sends add no heap
// call per frame. A socket of the test's own receives the MAVLink frames
// (and is never read: its buffer holds the whole run), so that no frame is
// dropped and both runs print summaries of the same shape.
TEST(WholeProcessAllocationMavlink, LongerReplayWithMavlinkAndMcapMakesNoMoreHeapCalls) {
  if (!support::malloc_counter_active()) GTEST_SKIP() << "malloc is owned by the sanitizer runtime";
  UdpReceiver rx;
  ASSERT_NO_FATAL_FAILURE(bind_loopback_udp(&rx, 1 << 20));
  const std::string& link = rx.link;
  ScratchDir dir("alloc_mavlink");
  const std::string short_log = (dir / "f020.unolog").string(), long_log = (dir / "f060.unolog").string();
  ASSERT_EQ(run_cli(cli::record_command, {"record", "synthetic:car", short_log, "--max-frames", "20", "--quiet"}), 0);
  ASSERT_EQ(run_cli(cli::record_command, {"record", "synthetic:car", long_log, "--max-frames", "60", "--quiet"}), 0);
  const auto run = [&](const std::string& log, const std::string& trajectory) {
    const int port = free_tcp_port();
    const std::string listen = "127.0.0.1:" + std::to_string(port);
    const std::uint64_t before = support::malloc_count();
    support::set_malloc_counting(true);
    int rc = -1;
    std::uint64_t received = 0;
    {
      LiveViewClient client(port);
      rc = run_cli(cli::run_command, {"run", log, "--out", trajectory, "--threads", "3", "--quiet", "--camera-height",
                                      "1.6", "--mavlink", link, "--foxglove", listen, "--foxglove-wait"});
      received = client.bytes_received();
    }
    support::set_malloc_counting(false);
    EXPECT_EQ(rc, 0);
    // The first image alone (240 x 320 x 4/3 bytes of base64) is more than this.
    EXPECT_GT(received, 100'000u) << "the client did not get the live view";
    return support::malloc_count() - before;
  };
  run(short_log, (dir / "t000.mcap").string());
  const std::uint64_t short_run = run(short_log, (dir / "t020.mcap").string());
  const std::uint64_t long_run = run(long_log, (dir / "t060.mcap").string());
  EXPECT_GT(short_run, 0u);
  EXPECT_EQ(long_run, short_run) << (long_run - short_run) << " heap calls in frames 20..59";
}

}  // namespace
}  // namespace uno::test
