#include "mavlink/mavlink_frame.hpp"

#include "mavlink/crc_mcrf4xx.hpp"

namespace uno::mavlink {

std::size_t encode_frame(const MessageId& message, const Endpoint& from, std::uint8_t sequence,
                         std::span<const std::uint8_t> payload, FrameBuffer& out) {
  if (payload.size() > kMaxPayloadBytes) return 0;
  std::size_t length = payload.size();
  while (length > 1 && payload[length - 1] == 0) --length;
  out[0] = kMagicV2;
  out[1] = static_cast<std::uint8_t>(length);
  out[2] = 0;  // incompat flags: not signed
  out[3] = 0;  // compat flags
  out[4] = sequence;
  out[5] = from.system_id;
  out[6] = from.component_id;
  out[7] = static_cast<std::uint8_t>(message.id & 0xFF);
  out[8] = static_cast<std::uint8_t>((message.id >> 8) & 0xFF);
  out[9] = static_cast<std::uint8_t>((message.id >> 16) & 0xFF);
  for (std::size_t i = 0; i < length; ++i) out[kHeaderBytes + i] = payload[i];
  CrcMcrf4xx crc;
  crc.update(out.data() + 1, kHeaderBytes - 1 + length);
  crc.update(message.crc_extra);
  out[kHeaderBytes + length] = static_cast<std::uint8_t>(crc.value() & 0xFF);
  out[kHeaderBytes + length + 1] = static_cast<std::uint8_t>(crc.value() >> 8);
  return kHeaderBytes + length + kChecksumBytes;
}

}  // namespace uno::mavlink
