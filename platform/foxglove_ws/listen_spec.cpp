#include "foxglove_ws/listen_spec.hpp"

#include <cstdlib>

namespace uno::platform {

std::string ListenSpec::describe() const {
  const bool ipv6 = host.find(':') != std::string::npos;
  return "ws://" +
         (host.empty() ? std::string("0.0.0.0")
          : ipv6       ? "[" + host + "]"
                       : host) +
         ":" + std::to_string(port);
}

Result<ListenSpec> parse_listen_spec(const std::string& text) {
  ListenSpec spec;
  std::string port = text;
  const std::size_t colon = text.rfind(':');
  if (colon != std::string::npos) {
    spec.host = text.substr(0, colon);
    port = text.substr(colon + 1);
    if (spec.host.size() >= 2 && spec.host.front() == '[' && spec.host.back() == ']') {
      spec.host = spec.host.substr(1, spec.host.size() - 2);
    }
  }
  char* end = nullptr;
  const long value = std::strtol(port.c_str(), &end, 10);
  if (port.empty() || *end != '\0' || value < 0 || value > 65535) {
    return usage_error("option '--foxglove' must be PORT or HOST:PORT (port 0..65535), got '" + text + "'");
  }
  spec.port = static_cast<int>(value);
  return spec;
}

}  // namespace uno::platform
