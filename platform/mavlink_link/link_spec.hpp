// What `--mavlink` names: udp:HOST:PORT (a datagram per frame, e.g. to
// mavlink-router or a simulator) or serial:/dev/ttyX:BAUD (a UART wired to
// the flight controller's TELEM port).
#pragma once

#include <string>

#include "uno/result.hpp"

namespace uno::platform {

struct LinkSpec {
  enum class Kind { kUdp, kSerial };
  Kind kind = Kind::kUdp;
  std::string host;  // udp
  int port = 0;      // udp
  std::string path;  // serial
  int baud = 0;      // serial

  std::string describe() const;
};

Result<LinkSpec> parse_link_spec(const std::string& text);

}  // namespace uno::platform
