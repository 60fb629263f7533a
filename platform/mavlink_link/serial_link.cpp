// A raw serial port (8N1, no flow control, no echo), non-blocking. A frame
// the UART's buffer cannot take whole within kWriteBudgetMs is cut short:
// the receiver's parser drops it by its CRC and resynchronises on the next
// frame's start byte, and the sender goes on with fresh poses.
#include <fcntl.h>
#include <poll.h>
#include <unistd.h>

#include <cerrno>
#include <cstring>
#include <string>

#include <termios.h>

#include "mavlink_link/byte_link.hpp"

namespace uno::platform {
namespace {

constexpr int kWriteBudgetMs = 20;

struct BaudConstant {
  int baud;
  speed_t constant;
};

// The rates flight controllers' TELEM ports use (PX4: MAV_x_RATE, SER_TELx_BAUD).
constexpr BaudConstant kBauds[] = {{9600, B9600},      {19200, B19200},     {38400, B38400},     {57600, B57600},
                                   {115200, B115200},  {230400, B230400},   {460800, B460800},   {500000, B500000},
                                   {921600, B921600},  {1000000, B1000000}, {1500000, B1500000}, {2000000, B2000000},
                                   {3000000, B3000000}};

class SerialLink final : public ByteLink {
 public:
  explicit SerialLink(int fd) : fd_(fd) {}
  ~SerialLink() override { ::close(fd_); }
  SerialLink(const SerialLink&) = delete;
  SerialLink& operator=(const SerialLink&) = delete;

  Sent send(std::span<const std::uint8_t> frame) override {
    std::size_t done = 0;
    while (done < frame.size()) {
      const ssize_t n = ::write(fd_, frame.data() + done, frame.size() - done);
      if (n > 0) {
        done += static_cast<std::size_t>(n);
        continue;
      }
      if (n < 0 && errno != EAGAIN && errno != EINTR) break;
      pollfd p{fd_, POLLOUT, 0};
      if (::poll(&p, 1, kWriteBudgetMs) <= 0) break;
    }
    if (done == frame.size()) return Sent::kAll;
    last_error_ = errno != 0 ? errno : EAGAIN;
    return Sent::kDropped;
  }

 private:
  int fd_;
};

Error serial_error(const std::string& path, const char* step, int error) {
  return runtime_error("--mavlink serial:" + path + ": " + step + ": " + std::strerror(error));
}

}  // namespace

Result<std::unique_ptr<ByteLink>> open_serial_link(const std::string& path, int baud) {
  const BaudConstant* rate = nullptr;
  for (const BaudConstant& b : kBauds) {
    if (b.baud == baud) rate = &b;
  }
  if (rate == nullptr)
    return usage_error("--mavlink serial:" + path + ": unsupported baud rate " + std::to_string(baud));
  const int fd = ::open(path.c_str(), O_RDWR | O_NOCTTY | O_NONBLOCK | O_CLOEXEC);
  if (fd < 0) return serial_error(path, "open", errno);
  termios tio{};
  if (::tcgetattr(fd, &tio) != 0) {
    const int error = errno;
    ::close(fd);
    return serial_error(path, "not a terminal", error);
  }
  ::cfmakeraw(&tio);
  tio.c_cflag |= CLOCAL | CREAD;
  tio.c_cflag &= ~static_cast<tcflag_t>(CRTSCTS | CSTOPB);
  if (::cfsetispeed(&tio, rate->constant) != 0 || ::cfsetospeed(&tio, rate->constant) != 0 ||
      ::tcsetattr(fd, TCSANOW, &tio) != 0) {
    const int error = errno;
    ::close(fd);
    return serial_error(path, "set 8N1 raw mode", error);
  }
  return std::unique_ptr<ByteLink>(new SerialLink(fd));
}

}  // namespace uno::platform
