#include "foxglove_ws/http_upgrade.hpp"

#include <algorithm>
#include <cctype>
#include <cstdio>

#include "foxglove_ws/websocket_accept.hpp"

namespace uno::platform {
namespace {

bool equal_ignoring_case(std::string_view a, std::string_view b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i) {
    if (std::tolower(static_cast<unsigned char>(a[i])) != std::tolower(static_cast<unsigned char>(b[i]))) return false;
  }
  return true;
}

bool contains_ignoring_case(std::string_view text, std::string_view word) {
  for (std::size_t i = 0; i + word.size() <= text.size(); ++i) {
    if (equal_ignoring_case(text.substr(i, word.size()), word)) return true;
  }
  return false;
}

std::string_view trim(std::string_view s) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) s.remove_prefix(1);
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t' || s.back() == '\r')) s.remove_suffix(1);
  return s;
}

// The value of header `name` in the request's header lines, or "".
std::string_view header_value(std::string_view headers, std::string_view name) {
  for (std::size_t at = 0; at < headers.size();) {
    const std::size_t end = std::min(headers.find('\n', at), headers.size());
    const std::string_view line = headers.substr(at, end - at);
    const std::size_t colon = line.find(':');
    if (colon != std::string_view::npos && equal_ignoring_case(trim(line.substr(0, colon)), name)) {
      return trim(line.substr(colon + 1));
    }
    at = end + 1;
  }
  return {};
}

}  // namespace

UpgradeRequest parse_upgrade_request(std::string_view bytes) {
  UpgradeRequest request;
  const std::size_t end = bytes.find("\r\n\r\n");
  if (end == std::string_view::npos) return request;
  request.request_bytes = end + 4;
  const std::string_view headers = bytes.substr(0, end + 2);
  request.status = UpgradeRequest::Status::kReject;
  if (headers.substr(0, 4) != "GET ") {
    request.reason = "only GET opens a WebSocket";
  } else if (!contains_ignoring_case(header_value(headers, "Upgrade"), "websocket")) {
    request.reason = "this is a Foxglove WebSocket server: connect with the Foxglove app (ws://HOST:PORT)";
  } else if ((request.key = header_value(headers, "Sec-WebSocket-Key")).empty()) {
    request.reason = "no Sec-WebSocket-Key";
  } else if (!contains_ignoring_case(header_value(headers, "Sec-WebSocket-Protocol"), kFoxgloveSubprotocol)) {
    request.reason = "the client does not offer the subprotocol foxglove.websocket.v1";
  } else {
    request.status = UpgradeRequest::Status::kAccept;
  }
  return request;
}

std::size_t format_upgrade_response(const UpgradeRequest& request, char* out, std::size_t capacity) {
  int n = 0;
  if (request.status == UpgradeRequest::Status::kAccept) {
    const AcceptKey accept = websocket_accept(request.key);
    n = std::snprintf(out, capacity,
                      "HTTP/1.1 101 Switching Protocols\r\nUpgrade: websocket\r\nConnection: Upgrade\r\n"
                      "Sec-WebSocket-Accept: %s\r\nSec-WebSocket-Protocol: %.*s\r\n\r\n",
                      accept.data(), static_cast<int>(kFoxgloveSubprotocol.size()), kFoxgloveSubprotocol.data());
  } else {
    n = std::snprintf(out, capacity,
                      "HTTP/1.1 400 Bad Request\r\nContent-Type: text/plain\r\nConnection: close\r\n"
                      "Content-Length: %zu\r\n\r\n%s\n",
                      std::string_view(request.reason).size() + 1, request.reason);
  }
  return n > 0 && static_cast<std::size_t>(n) < capacity ? static_cast<std::size_t>(n) : 0;
}

}  // namespace uno::platform
