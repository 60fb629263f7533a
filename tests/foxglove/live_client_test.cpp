// A client that stops reading: its ring drops the OLDEST frames (counted)
// and, once it reads again, it gets the newest; a second server on a port
// in use fails up front. Over a socketpair, with the test as the client.
#include "foxglove_ws/live_client.hpp"

#include <sys/socket.h>
#include <unistd.h>

#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "foxglove_ws/foxglove_server.hpp"

namespace uno::platform {
namespace {

std::string read_all(int fd) {
  std::string got;
  char buffer[65536];
  for (ssize_t n; (n = ::recv(fd, buffer, sizeof buffer, MSG_DONTWAIT)) > 0;)
    got.append(buffer, static_cast<std::size_t>(n));
  return got;
}

void send_masked_text(int fd, const std::string& text) {
  std::vector<std::uint8_t> f{0x81,
                              static_cast<std::uint8_t>(0x80 | 126),
                              static_cast<std::uint8_t>(text.size() >> 8),
                              static_cast<std::uint8_t>(text.size()),
                              1,
                              2,
                              3,
                              4};
  for (std::size_t i = 0; i < text.size(); ++i) f.push_back(static_cast<std::uint8_t>(text[i] ^ (1 + i % 4)));
  ASSERT_EQ(::send(fd, f.data(), f.size(), 0), static_cast<ssize_t>(f.size()));
}

TEST(LiveClient, SlowClientDropsTheOldestFrames) {
  int fds[2];
  ASSERT_EQ(::socketpair(AF_UNIX, SOCK_STREAM, 0, fds), 0);
  const int small = 4096;
  ::setsockopt(fds[0], SOL_SOCKET, SO_SNDBUF, &small, sizeof small);
  ::setsockopt(fds[1], SOL_SOCKET, SO_RCVBUF, &small, sizeof small);
  io::PathStore path;
  LatestMessages latest;
  LiveClient client(path, latest);
  client.attach(fds[0]);
  const std::string request =
      "GET / HTTP/1.1\r\nUpgrade: websocket\r\nConnection: Upgrade\r\nSec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\n"
      "Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n";
  ASSERT_EQ(::send(fds[1], request.data(), request.size(), 0), static_cast<ssize_t>(request.size()));
  client.on_readable();
  while (client.wants_write()) {
    client.on_writable();
    read_all(fds[1]);
  }
  send_masked_text(fds[1], R"({"op":"subscribe","subscriptions":[{"id":5,"channelId":3}]})");
  client.on_readable();
  ASSERT_TRUE(client.subscribed(LiveChannel::kState));
  EXPECT_FALSE(client.subscribed(LiveChannel::kPose));
  // The peer does not read: far more frames than the ring and the socket hold.
  constexpr int kFrames = 5000;
  char text[64];
  for (int i = 0; i < kFrames; ++i) {
    const int n = std::snprintf(text, sizeof text, R"({"index":%d})", i);
    client.publish(LiveChannel::kState, static_cast<std::uint64_t>(i), {text, static_cast<std::size_t>(n)});
    client.publish(LiveChannel::kPose, 0, {text, static_cast<std::size_t>(n)});  // not subscribed: nothing
    client.on_writable();
  }
  const LiveClientCounters c = client.counters();
  EXPECT_GT(c.frames_dropped, 0u);
  EXPECT_LT(c.frames_sent + kClientQueueFrames + 1, static_cast<std::uint64_t>(kFrames));
  // Reading again: what arrives ends with the newest frame.
  std::string got;
  for (int round = 0; round < 1000 && client.wants_write(); ++round) {
    client.on_writable();
    got += read_all(fds[1]);
  }
  got += read_all(fds[1]);
  EXPECT_EQ(client.counters().frames_sent + client.counters().frames_dropped, static_cast<std::uint64_t>(kFrames) + 1);
  const std::string last = R"({"index":)" + std::to_string(kFrames - 1) + "}";
  ASSERT_GE(got.size(), last.size());
  EXPECT_EQ(got.substr(got.size() - last.size()), last);
  client.close();
  ::close(fds[1]);
}

TEST(FoxgloveServer, PortInUseFailsUpFront) {
  CameraIntrinsics camera;
  camera.fx = camera.fy = 100;
  camera.cx = 32;
  camera.cy = 24;
  camera.width = 64;
  camera.height = 48;
  auto first = FoxgloveServer::open(ListenSpec{"127.0.0.1", 0}, camera);
  ASSERT_TRUE(first) << first.error().message;
  auto second = FoxgloveServer::open(ListenSpec{"127.0.0.1", (*first)->port()}, camera);
  ASSERT_FALSE(second);
  EXPECT_EQ(second.error().code, ErrorCode::kRuntime);
  EXPECT_NE(second.error().message.find("cannot listen"), std::string::npos);
}

}  // namespace
}  // namespace uno::platform
