// write_synthetic_dataset produces the shared layout, and what it writes
// reads back as the frames, depth and poses of the sequence.
#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "support/synthetic_config.hpp"
#include "support/test_data.hpp"
#include "synthetic/depth_png.hpp"
#include "synthetic_test_util.hpp"
#include "uno/tools/image_io.hpp"
#include "uno/tools/synthetic.hpp"

namespace uno {
namespace {

std::vector<std::string> data_lines(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::vector<std::string> lines;
  for (std::string line; std::getline(in, line);) {
    if (!line.empty() && line[0] != '#') lines.push_back(line);
  }
  return lines;
}

SyntheticConfig small_config() {
  SyntheticConfig c = test::synthetic_config(MotionProfile::kCar, 3, 160, 120);
  c.render_depth = true;
  return c;
}

TEST(SyntheticDataset, WritesTheSharedLayout) {
  test::ScratchDir dir("synthetic_dataset");
  const SyntheticConfig c = small_config();
  ASSERT_TRUE(write_synthetic_dataset(c, dir.path().string()).ok());

  auto created = SyntheticSequence::create(c);
  ASSERT_TRUE(created.ok());
  SyntheticSequence& seq = **created;

  for (std::uint64_t i = 0; i < 3; ++i) {
    char name[16];
    std::snprintf(name, sizeof name, "%06d.png", static_cast<int>(i));
    Image image;
    ASSERT_TRUE(read_gray_image((dir / "images" / name).string(), &image).ok()) << name;
    auto frame = seq.render_frame(i);
    ASSERT_TRUE(frame.ok());
    ASSERT_EQ(image.width(), 160);
    ASSERT_EQ(image.height(), 120);
    EXPECT_EQ(test::fnv1a(image.view()), test::fnv1a(frame->image)) << name;

    std::vector<std::uint16_t> mm;
    int w = 0, h = 0;
    ASSERT_TRUE(read_u16_png((dir / "depth" / name).string(), &mm, &w, &h).ok()) << name;
    ASSERT_EQ(w, 160);
    ASSERT_EQ(h, 120);
    const std::span<const float> depth = seq.depth_m();
    int sky = 0;
    for (std::size_t k = 0; k < mm.size(); ++k) {
      ASSERT_EQ(mm[k], synthetic::depth_to_mm(depth[k])) << k;
      if (depth[k] > 0.0f && depth[k] < 60.0f) {
        ASSERT_NEAR(mm[k] * 1e-3, depth[k], 0.0005 + 1e-7 * depth[k]);
      }
      sky += mm[k] == 0;
    }
    EXPECT_GT(sky, 0);  // the street has sky: written as 0 = no surface
  }

  const auto times = data_lines(dir / "times.txt");
  ASSERT_EQ(times.size(), 3u);
  EXPECT_EQ(times[0], "0.000000000");
  EXPECT_EQ(times[1], "0.100000000");
  EXPECT_EQ(times[2], "0.200000000");

  const auto calib = data_lines(dir / "calib.txt");
  ASSERT_EQ(calib.size(), 2u);
  EXPECT_EQ(calib[0], "125 125 79.5 59.5 0 0 0 0");
  EXPECT_EQ(calib[1], "160 120");

  const auto gt = data_lines(dir / "groundtruth.txt");
  ASSERT_EQ(gt.size(), 3u);
  for (std::size_t i = 0; i < 3; ++i) {
    std::istringstream fields(gt[i]);
    double t, tx, ty, tz, qx, qy, qz, qw;
    ASSERT_TRUE(fields >> t >> tx >> ty >> tz >> qx >> qy >> qz >> qw) << gt[i];
    const SE3& T = seq.groundtruth()[i].T_world_cam;
    EXPECT_NEAR(t, 0.1 * i, 1e-12);
    EXPECT_NEAR(tx, T.translation().x(), 1e-9);
    EXPECT_NEAR(ty, T.translation().y(), 1e-9);
    EXPECT_NEAR(tz, T.translation().z(), 1e-9);
    EXPECT_GE(qw, 0.0);
    const Mat3 R = Quat(qw, qx, qy, qz).normalized().toRotationMatrix();
    EXPECT_TRUE(R.isApprox(T.rotation(), 1e-8));
  }
}

TEST(SyntheticDataset, WithoutDepthWritesNoDepthFolder) {
  test::ScratchDir dir("synthetic_dataset_nodepth");
  SyntheticConfig c = small_config();
  c.frames = 1;
  c.render_depth = false;
  ASSERT_TRUE(write_synthetic_dataset(c, dir.path().string()).ok());
  EXPECT_TRUE(std::filesystem::exists(dir / "images" / "000000.png"));
  EXPECT_FALSE(std::filesystem::exists(dir / "depth"));
}

TEST(SyntheticDataset, ErrorsNameTheProblem) {
  SyntheticConfig c = small_config();
  c.frames = -5;
  const Status bad_config = write_synthetic_dataset(c, "/tmp/unused");
  ASSERT_FALSE(bad_config.ok());
  EXPECT_EQ(bad_config.error().code, ErrorCode::kUsage);

  test::ScratchDir dir("synthetic_dataset_blocked");
  // A file where the folder should go.
  std::ofstream(dir / "blocked") << "x";
  const Status blocked = write_synthetic_dataset(small_config(), (dir / "blocked").string());
  ASSERT_FALSE(blocked.ok());
  EXPECT_NE(blocked.error().message.find("blocked"), std::string::npos);
}

TEST(DepthPng, MillimetreCodes) {
  EXPECT_EQ(synthetic::depth_to_mm(0.0f), 0);
  EXPECT_EQ(synthetic::depth_to_mm(-1.0f), 0);
  EXPECT_EQ(synthetic::depth_to_mm(1.2345f), 1235);
  EXPECT_EQ(synthetic::depth_to_mm(0.0001f), 1);  // a surface never reads as "none"
  EXPECT_EQ(synthetic::depth_to_mm(100.0f), synthetic::kMaxDepthCodeMm);
}

}  // namespace
}  // namespace uno
