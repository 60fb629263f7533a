// The live view's bytes: SHA-1 and the accept key against the published
// vectors (FIPS 180 examples, RFC 6455's handshake example), frame headers
// and masked client frames, the upgrade request, the client requests.
#include <cstring>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "foxglove_ws/foxglove_protocol.hpp"
#include "foxglove_ws/http_upgrade.hpp"
#include "foxglove_ws/listen_spec.hpp"
#include "foxglove_ws/websocket_accept.hpp"
#include "foxglove_ws/websocket_frame.hpp"

namespace uno::platform {
namespace {

std::string hex(const std::array<std::uint8_t, 20>& digest) {
  std::string out;
  char byte[3];
  for (const auto b : digest) {
    std::snprintf(byte, sizeof byte, "%02x", b);
    out += byte;
  }
  return out;
}

TEST(WebSocket, Sha1MatchesPublishedVectors) {
  EXPECT_EQ(hex(sha1("abc")), "a9993e364706816aba3e25717850c26c9cd0d89d");
  EXPECT_EQ(hex(sha1("")), "da39a3ee5e6b4b0d3255bfef95601890afd80709");
  EXPECT_EQ(hex(sha1("abcdbcdecdefdefgefghfghighijhijkijkljklmklmnlmnomnopnopq")),
            "84983e441c3bd26ebaae4aa1f95129e5e54670f1");
  EXPECT_EQ(hex(sha1(std::string(1000, 'a'))), "291e9a6c66994949b57ba5e650361e98fc36b1ba");
}

TEST(WebSocket, AcceptKeyOfTheRfcExample) {
  EXPECT_STREQ(websocket_accept("dGhlIHNhbXBsZSBub25jZQ==").data(), "s3pPLMBiTxaQ9kYGzzhZRbK+xOo=");
}

TEST(WebSocket, HeaderLengthsAtTheBoundaries) {
  std::uint8_t h[kMaxWsHeaderBytes];
  EXPECT_EQ(write_ws_header(WsOpcode::kText, 125, h), 2u);
  EXPECT_EQ(h[0], 0x81);
  EXPECT_EQ(h[1], 125);
  EXPECT_EQ(write_ws_header(WsOpcode::kBinary, 126, h), 4u);
  EXPECT_EQ(h[0], 0x82);
  EXPECT_EQ(h[1], 126);
  EXPECT_EQ((h[2] << 8) | h[3], 126);
  EXPECT_EQ(write_ws_header(WsOpcode::kBinary, 70000, h), 10u);
  EXPECT_EQ(h[1], 127);
  EXPECT_EQ((h[7] << 16) | (h[8] << 8) | h[9], 70000);
}

std::vector<std::uint8_t> masked_frame(std::uint8_t first, const std::string& payload) {
  std::vector<std::uint8_t> f{first, static_cast<std::uint8_t>(0x80 | payload.size()), 0x37, 0xfa, 0x21, 0x3d};
  for (std::size_t i = 0; i < payload.size(); ++i) f.push_back(static_cast<std::uint8_t>(payload[i] ^ f[2 + i % 4]));
  return f;
}

TEST(WebSocket, ClientFramesAreUnmaskedAndChecked) {
  auto f = masked_frame(0x81, "Hello");
  ClientFrame parsed = parse_client_frame(std::span(f.data(), 3), 100);
  EXPECT_EQ(parsed.status, ClientFrame::Status::kIncomplete);
  parsed = parse_client_frame(f, 100);
  ASSERT_EQ(parsed.status, ClientFrame::Status::kFrame);
  EXPECT_EQ(parsed.opcode, WsOpcode::kText);
  EXPECT_EQ(parsed.frame_bytes, f.size());
  EXPECT_EQ(std::string(reinterpret_cast<const char*>(f.data() + parsed.payload_offset), parsed.payload_bytes),
            "Hello");
  auto unmasked = masked_frame(0x81, "Hi");
  unmasked[1] &= 0x7F;
  EXPECT_EQ(parse_client_frame(unmasked, 100).status, ClientFrame::Status::kProtocolError);
  auto fragment = masked_frame(0x01, "Hi");
  EXPECT_EQ(parse_client_frame(fragment, 100).status, ClientFrame::Status::kProtocolError);
  auto big = masked_frame(0x81, "Hello");
  EXPECT_EQ(parse_client_frame(big, 4).status, ClientFrame::Status::kProtocolError);
}

TEST(WebSocket, UpgradeNeedsTheFoxgloveSubprotocol) {
  const std::string good =
      "GET / HTTP/1.1\r\nHost: x\r\nupgrade: WebSocket\r\nConnection: Upgrade\r\n"
      "Sec-WebSocket-Key: dGhlIHNhbXBsZSBub25jZQ==\r\nSec-WebSocket-Protocol: foxglove.websocket.v1\r\n\r\n";
  EXPECT_EQ(parse_upgrade_request(good.substr(0, good.size() - 2)).status, UpgradeRequest::Status::kIncomplete);
  const UpgradeRequest accepted = parse_upgrade_request(good);
  ASSERT_EQ(accepted.status, UpgradeRequest::Status::kAccept);
  EXPECT_EQ(accepted.request_bytes, good.size());
  char response[512];
  const std::size_t n = format_upgrade_response(accepted, response, sizeof response);
  const std::string text(response, n);
  EXPECT_NE(text.find("101 Switching Protocols"), std::string::npos);
  EXPECT_NE(text.find("Sec-WebSocket-Accept: s3pPLMBiTxaQ9kYGzzhZRbK+xOo=\r\n"), std::string::npos);
  EXPECT_NE(text.find("Sec-WebSocket-Protocol: foxglove.websocket.v1\r\n"), std::string::npos);
  std::string other = good;
  other.replace(other.find("foxglove.websocket.v1"), 21, "chat");
  const UpgradeRequest rejected = parse_upgrade_request(other);
  EXPECT_EQ(rejected.status, UpgradeRequest::Status::kReject);
  EXPECT_NE(std::string(response, format_upgrade_response(rejected, response, sizeof response)).find("400"),
            std::string::npos);
  EXPECT_EQ(parse_upgrade_request("GET / HTTP/1.1\r\nHost: x\r\n\r\n").status, UpgradeRequest::Status::kReject);
}

TEST(FoxgloveProtocol, SubscribeAndUnsubscribe) {
  ClientRequest r = parse_client_request(
      R"({"op":"subscribe","subscriptions":[{"id":0,"channelId":3},{"id":7,"channelId":1}]})");
  ASSERT_EQ(r.op, ClientRequest::Op::kSubscribe);
  ASSERT_EQ(r.count, 2u);
  EXPECT_EQ(r.subscriptions[0].id, 0u);
  EXPECT_EQ(r.subscriptions[0].channel_id, 3u);
  EXPECT_EQ(r.subscriptions[1].id, 7u);
  EXPECT_EQ(r.subscriptions[1].channel_id, 1u);
  r = parse_client_request(R"({ "op" : "unsubscribe", "subscriptionIds": [0, 12] })");
  ASSERT_EQ(r.op, ClientRequest::Op::kUnsubscribe);
  ASSERT_EQ(r.count, 2u);
  EXPECT_EQ(r.subscriptions[1].id, 12u);
  EXPECT_EQ(parse_client_request(R"({"op":"getParameters","parameterNames":[]})").op, ClientRequest::Op::kOther);
  EXPECT_EQ(parse_client_request(R"({"op":"subscribe","subscriptions":[{"id":1}]})").op, ClientRequest::Op::kMalformed);
}

TEST(FoxgloveProtocol, MessageDataHeaderIsLittleEndian) {
  std::uint8_t h[kMessageDataHeaderBytes];
  write_message_data_header(0x01020304u, 0x1112131415161718ull, h);
  const std::uint8_t want[] = {1, 4, 3, 2, 1, 0x18, 0x17, 0x16, 0x15, 0x14, 0x13, 0x12, 0x11};
  EXPECT_EQ(std::memcmp(h, want, sizeof want), 0);
}

TEST(FoxgloveProtocol, ListenSpecs) {
  auto s = parse_listen_spec("8765");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->port, 8765);
  EXPECT_TRUE(s->host.empty());
  s = parse_listen_spec("127.0.0.1:0");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->host, "127.0.0.1");
  s = parse_listen_spec("[::1]:9000");
  ASSERT_TRUE(s);
  EXPECT_EQ(s->host, "::1");
  EXPECT_EQ(s->describe(), "ws://[::1]:9000");
  EXPECT_FALSE(parse_listen_spec("host:"));
  EXPECT_FALSE(parse_listen_spec("70000"));
  EXPECT_FALSE(parse_listen_spec("x:8a"));
}

}  // namespace
}  // namespace uno::platform
