// `uno run --mavlink` end to end: the bytes uno sends over UDP and over a
// serial line (a pty pair) are captured here and decoded by the npm package
// node-mavlink (tests/node/check_mavlink.mjs), which checks every field of
// every ODOMETRY against the trajectory file of the same run. Skips, saying
// so, where node or the package is not installed (.ci/setup installs both).
#include <poll.h>
#include <sys/socket.h>
#include <unistd.h>

#include <atomic>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <netinet/in.h>
#include <pty.h>

#include "cli/cli_runner.hpp"
#include "support/test_data.hpp"

namespace uno::test {
namespace {

constexpr int kFrames = 40;
const std::string kRunArgs = "run synthetic:car --max-frames " + std::to_string(kFrames) +
                             " --threads 3 --camera-height 1.6 --mavlink-system 5 --mavlink-component 191";

// Why the decoder check cannot run here, or "" when it can.
std::string node_client_missing() {
  const std::filesystem::path package = std::filesystem::path(UNO_NODE_CLIENTS_DIR) / "node_modules/node-mavlink";
  if (!std::filesystem::exists(package / "package.json")) {
    return "node-mavlink is not installed in tests/node (.ci/setup runs npm ci there)";
  }
  if (run_shell("node --version").exit_code != 0) return "node is not installed (.ci/setup installs nodejs and npm)";
  return "";
}

// Collects what a file descriptor receives until stopped.
class Capture {
 public:
  explicit Capture(int fd) : fd_(fd), thread_([this] { run(); }) {}
  ~Capture() { stop(); }
  void stop() {
    stop_ = true;
    if (thread_.joinable()) thread_.join();
  }
  void save(const std::filesystem::path& path) const {
    std::ofstream(path, std::ios::binary)
        .write(reinterpret_cast<const char*>(bytes_.data()), static_cast<std::streamsize>(bytes_.size()));
  }
  std::size_t size() const { return bytes_.size(); }

 private:
  void run() {
    std::uint8_t buffer[4096];
    while (!stop_) {
      pollfd p{fd_, POLLIN, 0};
      if (::poll(&p, 1, 50) <= 0 || (p.revents & POLLIN) == 0) continue;
      const ssize_t n = ::read(fd_, buffer, sizeof buffer);
      if (n > 0) bytes_.insert(bytes_.end(), buffer, buffer + n);
    }
  }
  int fd_;
  std::atomic<bool> stop_{false};
  std::vector<std::uint8_t> bytes_;
  std::thread thread_;
};

unsigned long long reinitialisations(const std::string& output) {
  unsigned long long n = 0;
  const auto at = output.find("re-initialisations ");
  if (at != std::string::npos) std::sscanf(output.c_str() + at, "re-initialisations %llu", &n);
  return n;
}

// Runs uno with `link`, captures from fd, and has node-mavlink check it.
void run_and_decode(const std::string& name, int fd, const std::string& link) {
  ScratchDir dir(name);
  const auto trajectory = dir / "trajectory.txt", capture_file = dir / "capture.bin";
  Capture capture(fd);
  const CommandResult run = run_uno(kRunArgs + " --out " + trajectory.string() + " --mavlink " + link);
  std::this_thread::sleep_for(std::chrono::milliseconds(100));  // the last bytes in flight
  capture.stop();
  ASSERT_EQ(run.exit_code, 0) << run.output;
  EXPECT_NE(run.output.find("dropped 0 (queue full), 0 (link)"), std::string::npos) << run.output;
  ASSERT_GT(capture.size(), 0u);
  capture.save(capture_file);
  const CommandResult check = run_shell(
      "node " + (std::filesystem::path(UNO_NODE_CLIENTS_DIR) / "check_mavlink.mjs").string() + " " +
      capture_file.string() + " " + trajectory.string() + " " + std::to_string(kFrames) + " 5 191 " +
      std::to_string(reinitialisations(run.output)));
  EXPECT_EQ(check.exit_code, 0) << check.output;
  std::printf("%s", check.output.c_str());
}

TEST(MavlinkCli, UdpBytesDecodeToTheTrajectory) {
  if (const std::string missing = node_client_missing(); !missing.empty()) GTEST_SKIP() << missing;
  const int rx = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(rx, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(rx, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  int buffer_bytes = 1 << 20;  // the whole run, should the capture thread be descheduled
  ::setsockopt(rx, SOL_SOCKET, SO_RCVBUF, &buffer_bytes, sizeof buffer_bytes);
  socklen_t len = sizeof addr;
  ASSERT_EQ(::getsockname(rx, reinterpret_cast<sockaddr*>(&addr), &len), 0);
  run_and_decode("mavlink_udp", rx, "udp:127.0.0.1:" + std::to_string(ntohs(addr.sin_port)));
  ::close(rx);
}

TEST(MavlinkCli, SerialBytesThroughAPtyDecodeToTheTrajectory) {
  if (const std::string missing = node_client_missing(); !missing.empty()) GTEST_SKIP() << missing;
  int master = -1, slave = -1;
  char name[128];
  ASSERT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
  run_and_decode("mavlink_serial", master, std::string("serial:") + name + ":921600");
  ::close(slave);
  ::close(master);
}

TEST(MavlinkCli, RefusesWithoutAScaleSource) {
  const CommandResult run = run_uno("run synthetic:car --max-frames 5 --mavlink udp:127.0.0.1:14540");
  EXPECT_EQ(run.exit_code, 2) << run.output;
  EXPECT_NE(run.output.find("without a metric scale"), std::string::npos) << run.output;
  EXPECT_NE(run.output.find("--camera-height"), std::string::npos) << run.output;
  EXPECT_EQ(run_uno("run synthetic:car --max-frames 5 --mavlink-system 3").exit_code, 2);
  EXPECT_EQ(run_uno("run synthetic:car --max-frames 5 --camera-height 1.6 --mavlink tcp:x:1").exit_code, 2);
  EXPECT_EQ(run_uno("run synthetic:car --max-frames 5 --camera-height -1").exit_code, 2);
}

}  // namespace
}  // namespace uno::test
