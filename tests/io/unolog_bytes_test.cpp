// The replay log's exact bytes, written out by hand from the layout in
// io/unolog_format.hpp: fields little-endian whatever the host, doubles as
// their IEEE-754 bit patterns, CRCs as zlib computes them (the expected
// CRC values below come from Python's zlib.crc32, not from uno).
#include <cstdint>
#include <initializer_list>
#include <vector>

#include <gtest/gtest.h>

#include "io/unolog_header.hpp"
#include "io/unolog_writer.hpp"
#include "support/test_data.hpp"
#include "unolog_test_util.hpp"

namespace uno::io {
namespace {

// radtan 4x2, fx 500, fy 250, cx 1.5, cy 0.5, k1 -0.25, description "ab".
Camera byte_test_camera() {
  const CameraIntrinsics k{.type = CameraModelType::kRadTan,
                           .fx = 500.0,
                           .fy = 250.0,
                           .cx = 1.5,
                           .cy = 0.5,
                           .dist = {-0.25, 0, 0, 0, 0},
                           .width = 4,
                           .height = 2};
  auto camera = Camera::create(k);
  EXPECT_TRUE(camera.ok()) << camera.error().message;
  return *camera;
}

// push_back one by one: GCC 12 flags vector::insert of small arrays with
// a false -Warray-bounds.
void append(std::vector<std::uint8_t>* bytes, std::initializer_list<std::uint8_t> more) {
  for (const std::uint8_t b : more) bytes->push_back(b);
}

void append_repeated(std::vector<std::uint8_t>* bytes, int count, std::uint8_t value) {
  for (int i = 0; i < count; ++i) bytes->push_back(value);
}

std::vector<std::uint8_t> expected_header(std::uint8_t count_byte, std::uint32_t crc) {
  std::vector<std::uint8_t> b = {
      0x89, 'U', 'N', 'O', 'L', 'O', 'G', '\n',        // magic
      0x01, 0x00, 0x00, 0x00,                          // format_version 1
      0x7A, 0x00, 0x00, 0x00,                          // header_bytes 122
      0x01, 0x00, 0x00, 0x00,                          // pixel_format gray8
      0x02, 0x00, 0x00, 0x00,                          // camera_model radtan
      0x04, 0x00, 0x00, 0x00,                          // width 4
      0x02, 0x00, 0x00, 0x00,                          // height 2
      0x00, 0x00, 0x00, 0x00, 0x00, 0x40, 0x7F, 0x40,  // fx 500.0
      0x00, 0x00, 0x00, 0x00, 0x00, 0x40, 0x6F, 0x40,  // fy 250.0
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xF8, 0x3F,  // cx 1.5
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xE0, 0x3F,  // cy 0.5
      0x00, 0x00, 0x00, 0x00, 0x00, 0x00, 0xD0, 0xBF,  // k1 -0.25
  };
  append_repeated(&b, 4 * 8, 0x00);  // k2 p1 p2 k3 = 0.0
  b.push_back(count_byte);            // frame_count, u64
  append_repeated(&b, 7, count_byte == 0xFF ? 0xFF : 0x00);
  append(&b, {0x02, 0x00, 0x00, 0x00, 'a', 'b'});  // description "ab"
  for (int i = 0; i < 4; ++i) b.push_back(static_cast<std::uint8_t>(crc >> (8 * i)));
  return b;
}

TEST(UnologBytes, HeaderAsFreshlyCreated) {
  UnologHeader header;
  header.intrinsics = byte_test_camera().intrinsics();
  header.description = "ab";
  EXPECT_EQ(encode_unolog_header(header), expected_header(0xFF, 0xACDC2D45u));
}

TEST(UnologBytes, WholeFileWithOneRecord) {
  test::ScratchDir dir("unolog");
  const auto path = dir / "one.unolog";
  auto writer = UnologWriter::create(path.string(), byte_test_camera(), "ab");
  ASSERT_TRUE(writer.ok()) << writer.error().message;
  // A padded view (stride 6): the padding 0xAA must not reach the file.
  const std::uint8_t pixels[] = {0x00, 0x01, 0x7F, 0x80, 0xAA, 0xAA, 0xFE, 0xFF, 0x10, 0x20, 0xAA, 0xAA};
  const Frame frame{0x0102030405060708ull, -2, ImageView{pixels, 4, 2, 6}};
  ASSERT_TRUE((*writer)->write(frame).ok());
  ASSERT_TRUE((*writer)->close().ok());

  std::vector<std::uint8_t> expected = expected_header(0x01, 0x03E2DD82u);  // frame_count 1 after close
  append(&expected, {
      'U', 'R', 'E', 'C',                              // marker
      0x08, 0x00, 0x00, 0x00,                          // payload 8 bytes
      0x08, 0x07, 0x06, 0x05, 0x04, 0x03, 0x02, 0x01,  // frame_index 0x0102030405060708
      0xFE, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF, 0xFF,  // t_ns -2 (two's complement)
      0x00, 0x01, 0x7F, 0x80, 0xFE, 0xFF, 0x10, 0x20,  // pixels, rows packed
      0xDE, 0x14, 0x3A, 0x4F,                          // CRC32 0x4F3A14DE
  });
  EXPECT_EQ(test::read_bytes(path), expected);
  EXPECT_EQ((*writer)->bytes_written(), expected.size());
}

}  // namespace
}  // namespace uno::io
