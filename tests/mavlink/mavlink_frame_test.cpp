// The encoder's bytes against the MAVLink definitions: the CRC's check
// value, each message's CRC_EXTRA derived from its field list the way the
// MAVLink generator does (so the constants in mavlink_messages.hpp are not
// taken on trust), and the frame layout byte by byte.
#include "mavlink/mavlink_frame.hpp"

#include <cmath>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "mavlink/crc_mcrf4xx.hpp"
#include "mavlink/mavlink_messages.hpp"

namespace uno::mavlink {
namespace {

struct Field {
  std::string type;  // base type of an array
  std::string name;
  int array_length = 0;
};

// The generator's CRC_EXTRA: the CRC of "NAME " and of "type name " per
// field in wire order (extensions excluded), plus each array's length byte,
// folded to 8 bits.
std::uint8_t crc_extra(const std::string& message, const std::vector<Field>& fields) {
  CrcMcrf4xx crc;
  const auto text = [&crc](const std::string& s) {
    crc.update(reinterpret_cast<const std::uint8_t*>(s.data()), s.size());
  };
  text(message + " ");
  for (const Field& f : fields) {
    text(f.type + " " + f.name + " ");
    if (f.array_length > 0) crc.update(static_cast<std::uint8_t>(f.array_length));
  }
  return static_cast<std::uint8_t>((crc.value() & 0xFF) ^ (crc.value() >> 8));
}

TEST(MavlinkCrc, CheckValue) {
  CrcMcrf4xx crc;
  const char* check = "123456789";
  crc.update(reinterpret_cast<const std::uint8_t*>(check), 9);
  EXPECT_EQ(crc.value(), 0x6F91);
}

TEST(MavlinkCrc, CrcExtraOfHeartbeatAndOdometry) {
  EXPECT_EQ(crc_extra("HEARTBEAT", {{"uint32_t", "custom_mode"},
                                    {"uint8_t", "type"},
                                    {"uint8_t", "autopilot"},
                                    {"uint8_t", "base_mode"},
                                    {"uint8_t", "system_status"},
                                    {"uint8_t", "mavlink_version"}}),
            kHeartbeatId.crc_extra);
  EXPECT_EQ(crc_extra("ODOMETRY", {{"uint64_t", "time_usec"},
                                   {"float", "x"},
                                   {"float", "y"},
                                   {"float", "z"},
                                   {"float", "q", 4},
                                   {"float", "vx"},
                                   {"float", "vy"},
                                   {"float", "vz"},
                                   {"float", "rollspeed"},
                                   {"float", "pitchspeed"},
                                   {"float", "yawspeed"},
                                   {"float", "pose_covariance", 21},
                                   {"float", "velocity_covariance", 21},
                                   {"uint8_t", "frame_id"},
                                   {"uint8_t", "child_frame_id"}}),
            kOdometryId.crc_extra);
}

TEST(MavlinkFrame, HeartbeatBytes) {
  FrameBuffer frame;
  const std::size_t n = encode(HeartbeatMessage{}, Endpoint{7, 197}, 42, frame);
  ASSERT_EQ(n, kHeaderBytes + kHeartbeatPayloadBytes + kChecksumBytes);
  const std::vector<std::uint8_t> header(frame.begin(), frame.begin() + kHeaderBytes);
  EXPECT_EQ(header, (std::vector<std::uint8_t>{0xFD, 9, 0, 0, 42, 7, 197, 0, 0, 0}));
  // custom_mode 0 (4 bytes), type 18, autopilot 8, base_mode 0, status 4, version 3
  const std::vector<std::uint8_t> payload(frame.begin() + kHeaderBytes, frame.begin() + kHeaderBytes + 9);
  EXPECT_EQ(payload, (std::vector<std::uint8_t>{0, 0, 0, 0, 18, 8, 0, 4, 3}));
  CrcMcrf4xx crc;
  crc.update(frame.data() + 1, kHeaderBytes - 1 + 9);
  crc.update(kHeartbeatId.crc_extra);
  EXPECT_EQ(frame[n - 2] | (frame[n - 1] << 8), crc.value());
}

TEST(MavlinkFrame, TrailingZerosAreNotSent) {
  FrameBuffer frame;
  const std::uint8_t payload[6] = {5, 0, 3, 0, 0, 0};
  EXPECT_EQ(encode_frame(MessageId{300, 1}, Endpoint{}, 0, payload, frame), kHeaderBytes + 3 + kChecksumBytes);
  EXPECT_EQ(frame[1], 3);
  EXPECT_EQ(frame[7], 300 & 0xFF);
  EXPECT_EQ(frame[8], 300 >> 8);
  const std::uint8_t zeros[4] = {};
  EXPECT_EQ(encode_frame(MessageId{1, 1}, Endpoint{}, 0, zeros, frame), kHeaderBytes + 1 + kChecksumBytes);
}

TEST(MavlinkFrame, OdometryPayloadLayout) {
  OdometryMessage m;
  m.time_usec = 0x0102030405060708ull;
  m.position_m = {1.5f, -2.0f, 3.25f};
  m.pose_covariance[0] = std::nanf("");
  m.quality = -1;
  m.reset_counter = 3;
  OdometryPayload payload;
  pack(m, payload);
  EXPECT_EQ(payload[0], 0x08);
  EXPECT_EQ(payload[7], 0x01);
  float x = 0;
  std::memcpy(&x, payload.data() + 8, 4);  // the test host is little-endian (x86-64, aarch64, armhf)
  EXPECT_EQ(x, 1.5f);
  float cov0 = 0;
  std::memcpy(&cov0, payload.data() + 60, 4);
  EXPECT_TRUE(std::isnan(cov0));
  EXPECT_EQ(payload[228], kFrameLocalFrd);
  EXPECT_EQ(payload[229], kFrameBodyFrd);
  EXPECT_EQ(payload[230], 3);
  EXPECT_EQ(payload[231], kEstimatorVision);
  EXPECT_EQ(payload[232], 0xFF);
}

}  // namespace
}  // namespace uno::mavlink
