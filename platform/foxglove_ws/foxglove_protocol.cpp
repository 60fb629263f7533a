#include "foxglove_ws/foxglove_protocol.hpp"

#include <algorithm>
#include <cstdio>

namespace uno::platform {
namespace {

// The unsigned integer after "key": at or after `from`, before `end`; npos if none.
std::size_t find_number(std::string_view json, std::string_view key, std::size_t from, std::size_t end,
                        std::uint32_t* value) {
  char quoted[32];
  const int n = std::snprintf(quoted, sizeof quoted, "\"%.*s\"", static_cast<int>(key.size()), key.data());
  const std::size_t at = json.find(std::string_view(quoted, static_cast<std::size_t>(n)), from);
  if (at == std::string_view::npos || at >= end) return std::string_view::npos;
  std::size_t i = at + static_cast<std::size_t>(n);
  while (i < end && (json[i] == ' ' || json[i] == ':')) ++i;
  if (i >= end || json[i] < '0' || json[i] > '9') return std::string_view::npos;
  std::uint64_t v = 0;
  for (; i < end && json[i] >= '0' && json[i] <= '9'; ++i) v = v * 10 + static_cast<std::uint64_t>(json[i] - '0');
  if (v > 0xFFFFFFFFu) return std::string_view::npos;
  *value = static_cast<std::uint32_t>(v);
  return i;
}

// The array of `key`: [open, close) offsets, or false.
bool find_array(std::string_view json, std::string_view key, std::size_t* open, std::size_t* close) {
  const std::size_t at = json.find(key);
  if (at == std::string_view::npos) return false;
  *open = json.find('[', at);
  *close = *open == std::string_view::npos ? std::string_view::npos : json.find(']', *open);
  return *close != std::string_view::npos;
}

void parse_subscriptions(std::string_view json, ClientRequest& request) {
  std::size_t open = 0, close = 0;
  if (!find_array(json, "\"subscriptions\"", &open, &close)) {
    request.op = ClientRequest::Op::kMalformed;
    return;
  }
  for (std::size_t at = json.find('{', open); at < close && request.count < kMaxRequestSubscriptions;
       at = json.find('{', at + 1)) {
    const std::size_t end = std::min(json.find('}', at), close);
    ClientRequest::Subscription s;
    if (find_number(json, "id", at, end, &s.id) == std::string_view::npos ||
        find_number(json, "channelId", at, end, &s.channel_id) == std::string_view::npos) {
      request.op = ClientRequest::Op::kMalformed;
      return;
    }
    request.subscriptions[request.count++] = s;
  }
}

void parse_unsubscriptions(std::string_view json, ClientRequest& request) {
  std::size_t open = 0, close = 0;
  if (!find_array(json, "\"subscriptionIds\"", &open, &close)) {
    request.op = ClientRequest::Op::kMalformed;
    return;
  }
  for (std::size_t i = open + 1; i < close && request.count < kMaxRequestSubscriptions;) {
    if (json[i] < '0' || json[i] > '9') {
      ++i;
      continue;
    }
    std::uint64_t v = 0;
    for (; i < close && json[i] >= '0' && json[i] <= '9'; ++i) v = v * 10 + static_cast<std::uint64_t>(json[i] - '0');
    request.subscriptions[request.count++].id = static_cast<std::uint32_t>(v);
  }
}

}  // namespace

ClientRequest parse_client_request(std::string_view json) {
  ClientRequest request;
  // Both requests start with their op (JSON.stringify keeps insertion order), but any order is accepted.
  const std::size_t op = json.find("\"op\"");
  if (op == std::string_view::npos) {
    request.op = ClientRequest::Op::kMalformed;
    return request;
  }
  const std::size_t value = json.find('"', json.find(':', op));
  if (value == std::string_view::npos) return request;
  const std::string_view rest = json.substr(value);
  if (rest.substr(0, 11) == "\"subscribe\"") {
    request.op = ClientRequest::Op::kSubscribe;
    parse_subscriptions(json, request);
  } else if (rest.substr(0, 13) == "\"unsubscribe\"") {
    request.op = ClientRequest::Op::kUnsubscribe;
    parse_unsubscriptions(json, request);
  }
  return request;
}

std::size_t format_server_info(char* out, std::size_t capacity) {
  const int n = std::snprintf(out, capacity, R"({"op":"serverInfo","name":"uno","capabilities":[],"metadata":{}})");
  return n > 0 && static_cast<std::size_t>(n) < capacity ? static_cast<std::size_t>(n) : 0;
}

std::size_t format_advertise(char* out, std::size_t capacity) {
  // The schemas are JSON texts inside a JSON string: each '"' is escaped.
  std::size_t at = 0;
  auto put = [&](std::string_view text, bool escape) {
    for (const char c : text) {
      if (escape && (c == '"' || c == '\\')) {
        if (at + 1 < capacity) out[at] = '\\';
        ++at;
      }
      if (at + 1 < capacity) out[at] = c;
      ++at;
    }
  };
  put(R"({"op":"advertise","channels":[)", false);
  for (const io::FoxgloveChannelSpec& c : io::foxglove_channels()) {
    char head[160];
    std::snprintf(head, sizeof head, R"(%s{"id":%u,"topic":"%.*s","encoding":"json","schemaName":"%.*s",)",
                  c.id == LiveChannel::kPose ? "" : ",", static_cast<unsigned>(c.id), static_cast<int>(c.topic.size()),
                  c.topic.data(), static_cast<int>(c.schema_name.size()), c.schema_name.data());
    put(head, false);
    put(R"("schemaEncoding":"jsonschema","schema":")", false);
    put(c.schema, true);
    put("\"}", false);
  }
  put("]}", false);
  if (at >= capacity) return 0;
  out[at] = '\0';
  return at;
}

void write_message_data_header(std::uint32_t subscription_id, std::uint64_t t_ns, std::uint8_t* out) {
  out[0] = 0x01;
  for (int i = 0; i < 4; ++i) out[1 + i] = static_cast<std::uint8_t>(subscription_id >> (8 * i));
  for (int i = 0; i < 8; ++i) out[5 + i] = static_cast<std::uint8_t>(t_ns >> (8 * i));
}

}  // namespace uno::platform
