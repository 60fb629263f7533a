// A UDP socket of the test's own on a free port of 127.0.0.1, to receive
// what uno sends to the link spec `udp:127.0.0.1:PORT` (MAVLink frames).
#pragma once

#include <sys/socket.h>
#include <unistd.h>

#include <string>

#include <gtest/gtest.h>
#include <netinet/in.h>

namespace uno::test {

struct UdpReceiver {
  UdpReceiver() = default;
  UdpReceiver(const UdpReceiver&) = delete;
  UdpReceiver& operator=(const UdpReceiver&) = delete;
  ~UdpReceiver() {
    if (fd >= 0) ::close(fd);
  }

  int fd = -1;
  std::string link;  // "udp:127.0.0.1:PORT", the spec that sends here
};

// Binds *rx to a free loopback port. receive_buffer_bytes > 0 sets
// SO_RCVBUF: a socket read only after the run must hold all of it.
inline void bind_loopback_udp(UdpReceiver* rx, int receive_buffer_bytes = 0) {
  rx->fd = ::socket(AF_INET, SOCK_DGRAM, 0);
  ASSERT_GE(rx->fd, 0);
  sockaddr_in addr{};
  addr.sin_family = AF_INET;
  addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
  ASSERT_EQ(::bind(rx->fd, reinterpret_cast<sockaddr*>(&addr), sizeof addr), 0);
  if (receive_buffer_bytes > 0) {
    ::setsockopt(rx->fd, SOL_SOCKET, SO_RCVBUF, &receive_buffer_bytes, sizeof receive_buffer_bytes);
  }
  socklen_t len = sizeof addr;
  ASSERT_EQ(::getsockname(rx->fd, reinterpret_cast<sockaddr*>(&addr), &len), 0);
  rx->link = "udp:127.0.0.1:" + std::to_string(ntohs(addr.sin_port));
}

}  // namespace uno::test
