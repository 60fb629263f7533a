// The links and the sender: --mavlink's syntax, datagrams on a UDP socket,
// and a link that stops taking bytes (a pty nobody reads): the sink's
// write() must neither block nor grow, it drops and counts.
#include <fcntl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <chrono>
#include <thread>
#include <vector>

#include <gtest/gtest.h>
#include <pty.h>

#include "mavlink_link/link_spec.hpp"
#include "mavlink_link/mavlink_sink.hpp"
#include "support/loopback_udp.hpp"

namespace uno::platform {
namespace {

TEST(LinkSpec, ParsesUdpAndSerial) {
  auto udp = parse_link_spec("udp:127.0.0.1:14540");
  ASSERT_TRUE(udp.ok());
  EXPECT_EQ(udp->kind, LinkSpec::Kind::kUdp);
  EXPECT_EQ(udp->host, "127.0.0.1");
  EXPECT_EQ(udp->port, 14540);
  auto serial = parse_link_spec("serial:/dev/ttyAMA0:921600");
  ASSERT_TRUE(serial.ok());
  EXPECT_EQ(serial->path, "/dev/ttyAMA0");
  EXPECT_EQ(serial->baud, 921600);
  EXPECT_EQ(serial->describe(), "serial:/dev/ttyAMA0:921600");
  for (const char* bad : {"udp:host", "tcp:h:1", "udp::14540", "udp:h:0", "udp:h:70000", "serial:/dev/x:fast", "x"}) {
    auto parsed = parse_link_spec(bad);
    ASSERT_FALSE(parsed.ok()) << bad;
    EXPECT_EQ(parsed.error().code, ErrorCode::kUsage);
  }
  auto rate = open_serial_link("/dev/null", 12345);
  ASSERT_FALSE(rate.ok());
  EXPECT_NE(rate.error().message.find("unsupported baud rate"), std::string::npos);
}

PoseEstimate tracked(std::uint64_t index) {
  PoseEstimate e;
  e.index = index;
  e.t_ns = static_cast<TimeNs>(index) * 33'000'000;
  e.state = TrackingState::kTracking;
  return e;
}

TEST(MavlinkSink, SendsOneDatagramPerFrameAndAHeartbeatFirst) {
  test::UdpReceiver rx;
  ASSERT_NO_FATAL_FAILURE(test::bind_loopback_udp(&rx));
  auto sink = MavlinkSink::open(*parse_link_spec(rx.link), mavlink::Endpoint{3, 197});
  ASSERT_TRUE(sink.ok()) << sink.error().message;
  for (std::uint64_t i = 0; i < 5; ++i) ASSERT_TRUE((*sink)->write(tracked(i)).ok());
  ASSERT_TRUE((*sink)->flush().ok());
  std::uint8_t datagram[300];
  int odometry = 0, heartbeats = 0;
  timeval timeout{0, 200'000};
  ::setsockopt(rx.fd, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  for (ssize_t n; (n = ::recv(rx.fd, datagram, sizeof datagram, 0)) > 0;) {
    ASSERT_GE(n, 12);
    EXPECT_EQ(datagram[0], 0xFD);
    EXPECT_EQ(datagram[5], 3);
    const int id = datagram[7] | (datagram[8] << 8);
    if (odometry + heartbeats == 0) {
      EXPECT_EQ(id, 0) << "the heartbeat goes first";
    }
    (id == 331 ? odometry : heartbeats) += 1;
  }
  EXPECT_EQ(odometry, 5);
  EXPECT_GE(heartbeats, 1);
  EXPECT_EQ((*sink)->counters().odometry_sent, 5u);
}

// The "a HEARTBEAT at 1 Hz": with no pose at all (tracking not
// started), the sender thread still sends one every kHeartbeatPeriod.
TEST(MavlinkSink, HeartbeatsAtOneHertzWithoutPoses) {
  const int rx = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(rx, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(rx, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  socklen_t len = sizeof addr;
  ASSERT_EQ(::getsockname(rx, reinterpret_cast<sockaddr*>(&addr), &len), 0);
  timeval timeout{1, 500'000};
  ::setsockopt(rx, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  auto sink = MavlinkSink::open(*parse_link_spec("udp:127.0.0.1:" + std::to_string(ntohs(addr.sin_port))),
                                mavlink::Endpoint{});
  ASSERT_TRUE(sink.ok()) << sink.error().message;
  std::vector<std::chrono::steady_clock::time_point> arrivals;
  std::uint8_t datagram[300];
  while (arrivals.size() < 4) {
    const ssize_t n = ::recv(rx, datagram, sizeof datagram, 0);
    ASSERT_GE(n, 12) << "no heartbeat within 1.5 s";
    ASSERT_EQ(datagram[7] | (datagram[8] << 8), 0) << "only heartbeats without poses";
    arrivals.push_back(std::chrono::steady_clock::now());
  }
  sink->reset();
  ::close(rx);
  for (std::size_t i = 1; i < arrivals.size(); ++i) {
    const double period_s = std::chrono::duration<double>(arrivals[i] - arrivals[i - 1]).count();
    EXPECT_NEAR(period_s, 1.0, 0.15) << "heartbeat " << i;
  }
}

TEST(MavlinkSink, AStalledLinkDropsWithoutBlockingTheWriter) {
  int master = -1, slave = -1;
  char name[128];
  ASSERT_EQ(::openpty(&master, &slave, name, nullptr, nullptr), 0);
  auto sink = MavlinkSink::open(*parse_link_spec(std::string("serial:") + name + ":115200"), mavlink::Endpoint{});
  ASSERT_TRUE(sink.ok()) << sink.error().message;
  // Nobody reads the master: the pty's buffer (a few KB) fills, every
  // further frame waits its 20 ms budget and is cut, the queue fills.
  constexpr int kWrites = 2000;
  auto slowest = std::chrono::nanoseconds::zero();
  for (int i = 0; i < kWrites; ++i) {
    const auto start = std::chrono::steady_clock::now();
    ASSERT_TRUE((*sink)->write(tracked(static_cast<std::uint64_t>(i))).ok());
    slowest = std::max(slowest, std::chrono::steady_clock::now() - start);
    if (i % 100 == 0) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  const MavlinkCounters c = (*sink)->counters();
  EXPECT_GT(c.queue_dropped, 0u);
  EXPECT_LT(slowest, std::chrono::milliseconds(5)) << "write() waited on the link";
  sink->reset();
  ::close(master);
  ::close(slave);
}

}  // namespace
}  // namespace uno::platform
