// The Foxglove WebSocket protocol's messages (subprotocol
// foxglove.websocket.v1), bytes only: the server's JSON texts (serverInfo,
// advertise), the binary Message Data header, and the two client requests
// uno serves (subscribe, unsubscribe; others are ignored, as the protocol
// allows for capabilities the server did not announce).
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "io/foxglove_channels.hpp"

namespace uno::platform {

// uno's channels (io/foxglove_channels.hpp: shared with the MCAP file); their ids are the values.
using LiveChannel = io::FoxgloveChannel;
inline constexpr std::size_t kLiveChannelCount = io::kFoxgloveChannelCount;

// Subscriptions one client request can carry.
inline constexpr std::size_t kMaxRequestSubscriptions = 16;

struct ClientRequest {
  enum class Op { kOther, kSubscribe, kUnsubscribe, kMalformed };
  struct Subscription {
    std::uint32_t id = 0;
    std::uint32_t channel_id = 0;  // kSubscribe only
  };
  Op op = Op::kOther;
  std::array<Subscription, kMaxRequestSubscriptions> subscriptions{};
  std::size_t count = 0;
};

ClientRequest parse_client_request(std::string_view json);

// Each returns the text's length, 0 if it does not fit.
std::size_t format_server_info(char* out, std::size_t capacity);
std::size_t format_advertise(char* out, std::size_t capacity);

// Message Data: opcode 0x01, subscription id, timestamp (ns), little-endian.
inline constexpr std::size_t kMessageDataHeaderBytes = 13;
void write_message_data_header(std::uint32_t subscription_id, std::uint64_t t_ns, std::uint8_t* out);

}  // namespace uno::platform
