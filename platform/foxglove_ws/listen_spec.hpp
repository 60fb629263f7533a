// What `--foxglove` names: PORT (every interface: the view is watched from
// another machine, and it only ever sends), HOST:PORT or [IPv6]:PORT.
// Port 0 lets the kernel choose (the server says which).
#pragma once

#include <string>

#include "uno/result.hpp"

namespace uno::platform {

struct ListenSpec {
  std::string host;  // empty: every interface
  int port = 0;

  std::string describe() const;  // ws://HOST:PORT
};

Result<ListenSpec> parse_listen_spec(const std::string& text);

}  // namespace uno::platform
