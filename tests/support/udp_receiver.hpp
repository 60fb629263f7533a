// UdpReceiver: a UDP socket bound to a free loopback port, for tests that
// point `--mavlink udp:...` (or a MavlinkSink) at themselves. fd() < 0 if
// the socket could not be made; the buffer holds a whole short run.
#pragma once

#include <sys/socket.h>
#include <unistd.h>

#include <string>

#include <netinet/in.h>

namespace uno::test {

class UdpReceiver {
 public:
  explicit UdpReceiver(int buffer_bytes = 1 << 20) : fd_(::socket(AF_INET, SOCK_DGRAM, 0)) {
    sockaddr_in addr{};
    addr.sin_family = AF_INET;
    addr.sin_addr.s_addr = htonl(INADDR_LOOPBACK);
    socklen_t len = sizeof addr;
    if (fd_ < 0 || ::bind(fd_, reinterpret_cast<sockaddr*>(&addr), sizeof addr) != 0 ||
        ::getsockname(fd_, reinterpret_cast<sockaddr*>(&addr), &len) != 0) {
      close();
      return;
    }
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVBUF, &buffer_bytes, sizeof buffer_bytes);
    port_ = ntohs(addr.sin_port);
  }
  ~UdpReceiver() { close(); }
  UdpReceiver(const UdpReceiver&) = delete;
  UdpReceiver& operator=(const UdpReceiver&) = delete;

  int fd() const { return fd_; }
  // The --mavlink link spec that reaches this socket.
  std::string link() const { return "udp:127.0.0.1:" + std::to_string(port_); }
  void set_timeout_us(long timeout_us) {
    timeval timeout{timeout_us / 1'000'000, timeout_us % 1'000'000};
    ::setsockopt(fd_, SOL_SOCKET, SO_RCVTIMEO, &timeout, sizeof timeout);
  }
  void close() {
    if (fd_ >= 0) ::close(fd_);
    fd_ = -1;
  }

 private:
  int fd_;
  int port_ = 0;
};

}  // namespace uno::test
