#include "mavlink_link/link_spec.hpp"

#include <cerrno>
#include <cstdlib>

namespace uno::platform {
namespace {

Result<int> parse_positive(const std::string& text, const std::string& what, long max) {
  errno = 0;
  char* end = nullptr;
  const long value = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || errno != 0 || value <= 0 || value > max) {
    return usage_error("--mavlink: " + what + " '" + text + "' is not a number in 1.." + std::to_string(max));
  }
  return static_cast<int>(value);
}

Error bad_spec(const std::string& text) {
  return usage_error("--mavlink expects udp:HOST:PORT or serial:DEVICE:BAUD, got '" + text + "'");
}

}  // namespace

std::string LinkSpec::describe() const {
  return kind == Kind::kUdp ? "udp:" + host + ":" + std::to_string(port)
                            : "serial:" + path + ":" + std::to_string(baud);
}

// The last ':' splits off the port or baud rate, so that a device path or
// a bracket-less IPv6 host may hold ':' itself.
Result<LinkSpec> parse_link_spec(const std::string& text) {
  const auto first = text.find(':');
  const auto last = text.rfind(':');
  if (first == std::string::npos || last == first) return bad_spec(text);
  const std::string scheme = text.substr(0, first);
  const std::string middle = text.substr(first + 1, last - first - 1);
  const std::string number = text.substr(last + 1);
  if (middle.empty()) return bad_spec(text);
  LinkSpec spec;
  if (scheme == "udp") {
    auto port = parse_positive(number, "port", 65535);
    if (!port) return port.error();
    spec.kind = LinkSpec::Kind::kUdp;
    spec.host = middle;
    spec.port = *port;
  } else if (scheme == "serial") {
    auto baud = parse_positive(number, "baud rate", 4000000);
    if (!baud) return baud.error();
    spec.kind = LinkSpec::Kind::kSerial;
    spec.path = middle;
    spec.baud = *baud;
  } else {
    return bad_spec(text);
  }
  return spec;
}

}  // namespace uno::platform
