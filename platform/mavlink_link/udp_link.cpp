// A connected, non-blocking UDP socket: one datagram per frame, as
// mavlink-router, QGroundControl and PX4 SITL expect.
#include <fcntl.h>
#include <sys/socket.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include <netdb.h>

#include "mavlink_link/byte_link.hpp"

namespace uno::platform {
namespace {

class UdpLink final : public ByteLink {
 public:
  explicit UdpLink(int fd) : fd_(fd) {}
  ~UdpLink() override { ::close(fd_); }
  UdpLink(const UdpLink&) = delete;
  UdpLink& operator=(const UdpLink&) = delete;

  // EAGAIN/ENOBUFS (socket buffer full) and ECONNREFUSED (nobody listens
  // yet: the ICMP of an earlier datagram) all drop this frame only.
  Sent send(std::span<const std::uint8_t> frame) override {
    const ssize_t n = ::send(fd_, frame.data(), frame.size(), MSG_DONTWAIT | MSG_NOSIGNAL);
    if (n == static_cast<ssize_t>(frame.size())) return Sent::kAll;
    last_error_ = n < 0 ? errno : EMSGSIZE;
    return Sent::kDropped;
  }

 private:
  int fd_;
};

}  // namespace

Result<std::unique_ptr<ByteLink>> open_udp_link(const std::string& host, int port) {
  addrinfo hints{};
  hints.ai_family = AF_UNSPEC;
  hints.ai_socktype = SOCK_DGRAM;
  addrinfo* found = nullptr;
  const std::string service = std::to_string(port);
  if (const int rc = ::getaddrinfo(host.c_str(), service.c_str(), &hints, &found); rc != 0) {
    return usage_error("--mavlink udp:" + host + ":" + service + ": " + ::gai_strerror(rc));
  }
  int fd = -1;
  int error = 0;
  for (addrinfo* a = found; a != nullptr && fd < 0; a = a->ai_next) {
    fd = ::socket(a->ai_family, a->ai_socktype | SOCK_NONBLOCK | SOCK_CLOEXEC, a->ai_protocol);
    if (fd >= 0 && ::connect(fd, a->ai_addr, a->ai_addrlen) != 0) {
      error = errno;
      ::close(fd);
      fd = -1;
    } else if (fd < 0) {
      error = errno;
    }
  }
  ::freeaddrinfo(found);
  if (fd < 0) return runtime_error("--mavlink udp:" + host + ":" + service + ": " + std::strerror(error));
  return std::unique_ptr<ByteLink>(new UdpLink(fd));
}

Result<std::unique_ptr<ByteLink>> ByteLink::open(const LinkSpec& spec) {
  return spec.kind == LinkSpec::Kind::kUdp ? open_udp_link(spec.host, spec.port)
                                           : open_serial_link(spec.path, spec.baud);
}

}  // namespace uno::platform
