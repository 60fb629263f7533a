// ByteLink: where MAVLink frames leave the process (a connected UDP socket
// or a raw serial port), both non-blocking. Only the sender thread calls
// send(); a link that cannot take a frame now drops it: a late pose is of
// no use to a flight controller, and waiting would back the queue up.
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>

#include "mavlink_link/link_spec.hpp"
#include "uno/result.hpp"

namespace uno::platform {

class ByteLink {
 public:
  enum class Sent { kAll, kDropped };

  static Result<std::unique_ptr<ByteLink>> open(const LinkSpec& spec);
  virtual ~ByteLink() = default;
  virtual Sent send(std::span<const std::uint8_t> frame) = 0;
  // errno of the last dropped frame (0: none), for the run's summary.
  int last_error() const { return last_error_; }

 protected:
  int last_error_ = 0;
};

// The two kinds, for open() and the tests.
Result<std::unique_ptr<ByteLink>> open_udp_link(const std::string& host, int port);
Result<std::unique_ptr<ByteLink>> open_serial_link(const std::string& path, int baud);

}  // namespace uno::platform
