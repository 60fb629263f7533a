// A replay log gives back exactly what was recorded: pixels, indices,
// times, the camera model and every calibration double, bit for bit.
#include <bit>
#include <cstdint>
#include <cstring>

#include <gtest/gtest.h>

#include "io/unolog_reader.hpp"
#include "io/unolog_writer.hpp"
#include "support/synthetic_config.hpp"
#include "support/test_data.hpp"
#include "uno/tools/synthetic.hpp"
#include "unolog_test_util.hpp"

namespace uno::io {
namespace {

void expect_same_bits(const CameraIntrinsics& a, const CameraIntrinsics& b) {
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.width, b.width);
  EXPECT_EQ(a.height, b.height);
  const double av[4] = {a.fx, a.fy, a.cx, a.cy};
  const double bv[4] = {b.fx, b.fy, b.cx, b.cy};
  for (int i = 0; i < 4; ++i) EXPECT_EQ(std::bit_cast<std::uint64_t>(av[i]), std::bit_cast<std::uint64_t>(bv[i])) << i;
  for (std::size_t i = 0; i < a.dist.size(); ++i) {
    EXPECT_EQ(std::bit_cast<std::uint64_t>(a.dist[i]), std::bit_cast<std::uint64_t>(b.dist[i])) << "dist " << i;
  }
}

bool same_pixels(const ImageView& a, const ImageView& b) {
  if (a.width != b.width || a.height != b.height) return false;
  for (int y = 0; y < a.height; ++y) {
    if (std::memcmp(a.row(y), b.row(y), static_cast<std::size_t>(a.width)) != 0) return false;
  }
  return true;
}

TEST(UnologRoundTrip, SyntheticSequenceBitForBit) {
  const SyntheticConfig config = test::synthetic_config(MotionProfile::kDrone, 12, 160, 120);
  auto recorded = SyntheticSequence::create(config);
  ASSERT_TRUE(recorded.ok()) << recorded.error().message;
  test::ScratchDir dir("unolog");
  const auto path = dir / "drone.unolog";
  {
    auto writer = UnologWriter::create(path.string(), (*recorded)->camera(), (*recorded)->describe());
    ASSERT_TRUE(writer.ok()) << writer.error().message;
    while (true) {
      auto frame = (*recorded)->next();
      ASSERT_TRUE(frame.ok()) << frame.error().message;
      if (!frame->has_value()) break;
      ASSERT_TRUE((*writer)->write(**frame).ok());
    }
    ASSERT_TRUE((*writer)->close().ok());
  }

  auto reader = UnologReader::open(path.string());
  ASSERT_TRUE(reader.ok()) << reader.error().message;
  auto reference = SyntheticSequence::create(config);  // renders the same frames again
  ASSERT_TRUE(reference.ok());
  expect_same_bits((*reader)->camera().intrinsics(), (*reference)->camera().intrinsics());
  EXPECT_EQ((*reader)->mode(), SourceMode::kReplay);
  EXPECT_EQ((*reader)->frame_count(), std::optional<std::uint64_t>(12));
  EXPECT_EQ((*reader)->header().description, (*reference)->describe());
  EXPECT_NE((*reader)->describe().find(path.string()), std::string::npos);
  EXPECT_NE((*reader)->describe().find((*reference)->describe()), std::string::npos);
  int frames = 0;
  while (true) {
    auto got = (*reader)->next();
    auto want = (*reference)->next();
    ASSERT_TRUE(got.ok()) << got.error().message;
    ASSERT_TRUE(want.ok());
    ASSERT_EQ(got->has_value(), want->has_value()) << "frame " << frames;
    if (!got->has_value()) break;
    EXPECT_EQ((*got)->index, (*want)->index);
    EXPECT_EQ((*got)->t_ns, (*want)->t_ns);
    EXPECT_TRUE(same_pixels((*got)->image, (*want)->image)) << "frame " << frames;
    ++frames;
  }
  EXPECT_EQ(frames, 12);
  // The end is sticky: no phantom frames after it.
  auto after = (*reader)->next();
  ASSERT_TRUE(after.ok());
  EXPECT_FALSE(after->has_value());
}

TEST(UnologRoundTrip, DistortedCameraIndicesAndTimes) {
  const Camera camera = test::small_radtan_camera();
  test::ScratchDir dir("unolog");
  const auto path = dir / "radtan.unolog";
  test::write_test_log(path, camera, 5);
  auto reader = UnologReader::open(path.string());
  ASSERT_TRUE(reader.ok()) << reader.error().message;
  expect_same_bits((*reader)->camera().intrinsics(), camera.intrinsics());
  for (std::uint64_t i = 0; i < 5; ++i) {
    auto frame = (*reader)->next();
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    ASSERT_TRUE(frame->has_value());
    EXPECT_EQ((*frame)->index, test::frame_index(i));
    EXPECT_EQ((*frame)->t_ns, test::frame_time(i));
    EXPECT_TRUE(same_pixels((*frame)->image, test::frame_image(i, camera.width(), camera.height()).view()));
  }
  auto end = (*reader)->next();
  ASSERT_TRUE(end.ok());
  EXPECT_FALSE(end->has_value());
}

TEST(UnologRoundTrip, FisheyeCamera) {
  const CameraIntrinsics k{.type = CameraModelType::kKannalaBrandt,
                           .fx = 190.97847715128717,
                           .fy = 190.9733070521226,
                           .cx = 31.5,
                           .cy = 23.25,
                           .dist = {0.0034823894022493434, 0.0007150348452162257, -0.0020532361418706202,
                                    0.00020293673591811182, 0},
                           .width = 64,
                           .height = 48};
  auto camera = Camera::create(k);
  ASSERT_TRUE(camera.ok()) << camera.error().message;
  test::ScratchDir dir("unolog");
  test::write_test_log(dir / "kb.unolog", *camera, 1);
  auto reader = UnologReader::open((dir / "kb.unolog").string());
  ASSERT_TRUE(reader.ok()) << reader.error().message;
  expect_same_bits((*reader)->camera().intrinsics(), k);
}

TEST(UnologRoundTrip, UnclosedLogReadsToItsLastRecord) {
  // What a recorder killed mid-run leaves: records flushed, count unknown.
  const Camera camera = test::small_radtan_camera();
  test::ScratchDir dir("unolog");
  const auto path = dir / "unclosed.unolog";
  test::write_test_log(path, camera, 4, /*close=*/false);
  auto reader = UnologReader::open(path.string());
  ASSERT_TRUE(reader.ok()) << reader.error().message;
  EXPECT_FALSE((*reader)->frame_count().has_value());
  int frames = 0;
  while (true) {
    auto frame = (*reader)->next();
    ASSERT_TRUE(frame.ok()) << frame.error().message;
    if (!frame->has_value()) break;
    ++frames;
  }
  EXPECT_EQ(frames, 4);
}

TEST(UnologRoundTrip, LongDescriptionIsShortenedAtACharacterBoundary) {
  std::string description;
  while (description.size() < kMaxDescriptionBytes + 10) description += "\xC3\xA9";  // U+00E9, 2 bytes
  description = "x" + description;  // odd offset: the byte limit falls inside a character
  test::ScratchDir dir("unolog");
  const auto path = dir / "long.unolog";
  {
    auto writer = UnologWriter::create(path.string(), test::small_radtan_camera(), description);
    ASSERT_TRUE(writer.ok());
    ASSERT_TRUE((*writer)->close().ok());
  }
  auto reader = UnologReader::open(path.string());
  ASSERT_TRUE(reader.ok()) << reader.error().message;
  const std::string& stored = (*reader)->header().description;
  EXPECT_LE(stored.size(), kMaxDescriptionBytes);
  EXPECT_GE(stored.size(), kMaxDescriptionBytes - 1);
  EXPECT_EQ(description.compare(0, stored.size(), stored), 0);
  EXPECT_NE(static_cast<unsigned char>(stored.back()), 0xC3u);  // no dangling lead byte
}

TEST(UnologRoundTrip, WriterRefusesAFrameOfTheWrongSize) {
  test::ScratchDir dir("unolog");
  auto writer = UnologWriter::create((dir / "w.unolog").string(), test::small_radtan_camera(32, 24), "");
  ASSERT_TRUE(writer.ok());
  const Image wrong = test::frame_image(0, 16, 24);
  const Status s = (*writer)->write(Frame{0, 0, wrong.view()});
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("16x24"), std::string::npos) << s.error().message;
  EXPECT_EQ((*writer)->records_written(), 0u);
}

}  // namespace
}  // namespace uno::io
