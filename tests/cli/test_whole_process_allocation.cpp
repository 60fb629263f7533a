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
#include <filesystem>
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

// Records `source` at short_frames and long_frames, then runs both (after a
// warm-up: what a process pays once, the first stage threads' start-up and
// stdio buffers, is not a per-frame cost) into OUT files of `suffix`, which
// must make as many heap calls (with `model`, if given). Returns the size of
// the long run's OUT.
std::uintmax_t expect_no_heap_call_per_frame(const std::string& source, int short_frames, int long_frames,
                                             const std::string& suffix, int threads, const std::string& model = "") {
  ScratchDir dir("alloc" + suffix);
  // Names of equal length (f030, f120): a path one character longer can cost an allocation.
  const auto name = [](const char* prefix, int frames) {
    char text[16];
    std::snprintf(text, sizeof text, "%s%03d", prefix, frames);
    return std::string(text);
  };
  const auto log = [&](int frames) { return (dir / (name("f", frames) + ".unolog")).string(); };
  const auto out = [&](int frames) { return dir / (name("t", frames) + suffix); };
  for (const int frames : {short_frames, long_frames}) {
    EXPECT_EQ(run_cli(cli::record_command,
                      {"record", source, log(frames), "--max-frames", std::to_string(frames), "--quiet"}),
              0);
  }
  mallocs_of_run(log(short_frames), (dir / (name("t", 0) + suffix)).string(), threads, model);
  const std::uint64_t short_run = mallocs_of_run(log(short_frames), out(short_frames).string(), threads, model);
  const std::uint64_t long_run = mallocs_of_run(log(long_frames), out(long_frames).string(), threads, model);
  EXPECT_GT(short_run, 0u) << "the counter saw no start-up allocation: it is not counting";
  EXPECT_EQ(long_run, short_run) << (long_run - short_run) << " heap calls in frames " << short_frames << ".."
                                 << long_frames - 1;
  std::error_code error;
  const std::uintmax_t bytes = std::filesystem::file_size(out(long_frames), error);
  return error ? 0 : bytes;
}

class WholeProcessAllocation : public ::testing::TestWithParam<int> {};

TEST_P(WholeProcessAllocation, LongerReplayMakesNoMoreHeapCalls) {
  if (!support::malloc_counter_active()) GTEST_SKIP() << "malloc is owned by the sanitizer runtime";
  expect_no_heap_call_per_frame("synthetic:drone", 30, 120, ".txt", GetParam());
}

TEST(WholeProcessAllocationWithModel, LongerReplayMakesNoMoreHeapCalls) {
  if (!support::malloc_counter_active()) GTEST_SKIP() << "malloc is owned by the sanitizer runtime";
  ScratchDir dir("alloc_model");
  const std::string model = (dir / "constructed.unomodel").string();
  {
    const auto bytes = nn::test::ConstructedModel().bytes();
    std::ofstream(model, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes.data()), static_cast<std::streamsize>(bytes.size()));
  }
  expect_no_heap_call_per_frame("synthetic:drone", 30, 90, ".txt", 4, model);
}

INSTANTIATE_TEST_SUITE_P(Threads, WholeProcessAllocation, ::testing::Values(1, 3, 4));

// An MCAP output alone (issue #29), inline (--threads 1: the frame copies,
// the image encoding and the chunk writes on the VO thread) and with the
// output stage on its own thread: the image channels, the path and the
// chunks add no heap call per frame.
class WholeProcessAllocationMcap : public ::testing::TestWithParam<int> {};

TEST_P(WholeProcessAllocationMcap, LongerReplayMakesNoMoreHeapCalls) {
  if (!support::malloc_counter_active()) GTEST_SKIP() << "malloc is owned by the sanitizer runtime";
  const std::uintmax_t bytes = expect_no_heap_call_per_frame("synthetic:car", 20, 60, ".mcap", GetParam());
  // Images in the file: 30 of ~77 kB (base64) at 5 Hz of the 10 Hz sequence's 6 s.
  EXPECT_GT(bytes, 30u * 70'000u) << "no image channels in the file";
}

INSTANTIATE_TEST_SUITE_P(Threads, WholeProcessAllocationMcap, ::testing::Values(1, 3));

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
