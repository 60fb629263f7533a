// Issue 28: an image folder of 0.png ... 39.png was read in byte order (0,
// 1, 10, 11, ..., 19, 2, 20, ...), scrambling the frames against times.txt.
// Folders are read in natural order; zero-padded names keep their order.
#include <algorithm>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "dataset/image_folder.hpp"
#include "dataset_fixtures.hpp"
#include "support/test_data.hpp"
#include "uno/tools/dataset.hpp"

namespace uno::test {
namespace {

namespace fs = std::filesystem;
using dataset::natural_name_less;

constexpr int kFrames = 40;
constexpr int kGreyStep = 6;  // frame i is uniformly i * kGreyStep: distinct for 40 frames

TEST(ImageFolderOrder, UnpaddedNumbersAreReadInNumericOrder) {
  ScratchDir dir("dataset");
  fs::create_directories(dir / "images");
  std::string times;
  for (int i = 0; i < kFrames; ++i) {
    Image image(8, 6);
    std::fill(image.data(), image.data() + 8 * 6, static_cast<std::uint8_t>(i * kGreyStep));
    ASSERT_TRUE(write_gray_png((dir / "images" / (std::to_string(i) + ".png")).string(), image.view()).ok());
    times += std::to_string(i) + ".0\n";
  }
  write_text(dir / "times.txt", times);
  write_text(dir / "calib.txt", "100 100 3.5 2.5\n8 6\n");
  auto dataset = open_dataset(dir.path().string());
  ASSERT_TRUE(dataset.ok()) << dataset.error().message;
  for (int i = 0; i < kFrames; ++i) {
    auto frame = dataset->source->next();
    ASSERT_TRUE(frame.ok() && frame->has_value()) << "frame " << i;
    EXPECT_EQ((*frame)->image.at(0, 0), i * kGreyStep) << "frame " << i << " is another file";
  }
}

TEST(ImageFolderOrder, NaturalOrderKeepsZeroPaddedNamesInByteOrder) {
  std::vector<std::string> padded;
  for (int i = 0; i < 1200; i += 7) {
    std::string name = std::to_string(i);
    padded.push_back(std::string(6 - name.size(), '0') + name + ".png");
  }
  padded.push_back("1403636579763555584.png");  // EuRoC: nanosecond stamps, one width
  padded.push_back("1403636579813555456.png");
  std::vector<std::string> byte_order = padded;
  std::sort(byte_order.begin(), byte_order.end());
  std::vector<std::string> natural = padded;
  std::sort(natural.begin(), natural.end(), natural_name_less);
  EXPECT_EQ(natural, byte_order);
}

TEST(ImageFolderOrder, NaturalOrderComparesDigitRunsAsNumbers) {
  EXPECT_TRUE(natural_name_less("2.png", "10.png"));
  EXPECT_FALSE(natural_name_less("10.png", "2.png"));
  EXPECT_TRUE(natural_name_less("frame_9_b.png", "frame_10_a.png"));
  EXPECT_TRUE(natural_name_less("cam1_2.png", "cam2_1.png"));
  EXPECT_TRUE(natural_name_less("a.png", "b.png"));
  EXPECT_TRUE(natural_name_less("1.png", "1a.png"));
  // Equal numbers written differently: byte order, so the order is total.
  EXPECT_TRUE(natural_name_less("007.png", "7.png"));
  EXPECT_FALSE(natural_name_less("7.png", "007.png"));
  EXPECT_FALSE(natural_name_less("7.png", "7.png"));
}

}  // namespace
}  // namespace uno::test
