// Replaying and recording allocate nothing per frame: the reader decodes
// into the record buffer sized at open, the writer streams from the view.
#include <gtest/gtest.h>

#include "io/unolog_reader.hpp"
#include "io/unolog_writer.hpp"
#include "support/allocation_counter.hpp"
#include "support/test_data.hpp"
#include "unolog_test_util.hpp"

namespace uno::io {
namespace {

constexpr int kFrames = 200;

TEST(UnologAllocation, ReplayAllocatesNothingPerFrame) {
  const Camera camera = test::small_radtan_camera(160, 120);
  test::ScratchDir dir("unolog");
  const auto path = dir / "alloc.unolog";
  test::write_test_log(path, camera, kFrames);
  auto reader = UnologReader::open(path.string());
  ASSERT_TRUE(reader.ok()) << reader.error().message;
  auto first = (*reader)->next();  // warm-up
  ASSERT_TRUE(first.ok() && first->has_value());

  const std::size_t before = test::allocation_count();
  int frames = 1;
  unsigned checksum = 0;
  while (true) {
    auto frame = (*reader)->next();
    if (!frame.ok() || !frame->has_value()) break;
    checksum += (*frame)->image.at(5, 5);
    ++frames;
  }
  const std::size_t allocations = test::allocation_count() - before;
  EXPECT_EQ(frames, kFrames);
  EXPECT_EQ(allocations, 0u) << "over " << frames - 1 << " frames (checksum " << checksum << ")";
}

TEST(UnologAllocation, RecordingAllocatesNothingPerFrame) {
  const Camera camera = test::small_radtan_camera(160, 120);
  const Image image = test::frame_image(0, camera.width(), camera.height());
  test::ScratchDir dir("unolog");
  auto writer = UnologWriter::create((dir / "w.unolog").string(), camera, "alloc");
  ASSERT_TRUE(writer.ok());
  ASSERT_TRUE((*writer)->write(Frame{0, 0, image.view()}).ok());  // warm-up (stdio buffer)

  const std::size_t before = test::allocation_count();
  for (int i = 1; i < kFrames; ++i) {
    if (!(*writer)->write(Frame{static_cast<std::uint64_t>(i), i * 1000, image.view()}).ok()) break;
  }
  const std::size_t allocations = test::allocation_count() - before;
  EXPECT_EQ((*writer)->records_written(), static_cast<std::uint64_t>(kFrames));
  EXPECT_EQ(allocations, 0u);
}

}  // namespace
}  // namespace uno::io
