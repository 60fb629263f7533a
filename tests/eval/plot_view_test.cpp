// The plot's top view: the ground plane when the cameras agree on a world
// down direction, else the axes of largest spread. Each case is built so
// that the two choices differ.
#include "eval/plot_view.hpp"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "eval_test_util.hpp"
#include "support/test_data.hpp"
#include "uno/tools/eval.hpp"

namespace uno {
namespace {

Mat3 from_columns(const Vec3& x, const Vec3& y, const Vec3& z) {
  Mat3 R;
  R.col(0) = x;
  R.col(1) = y;
  R.col(2) = z;
  return R;
}

// A car climbing a steep hill in a KITTI world (camera axes at the start:
// y down): it rises 8 m over 10 m forward and barely moves sideways, so the
// spread picks the side view y/z; the ground plane is x/z.
std::vector<SE3> kitti_hill_climb() {
  std::vector<SE3> poses;
  for (int i = 0; i < 20; ++i) {
    const double s = 0.5 * i;
    poses.emplace_back(so3_exp(Vec3(0, 0.02 * i, 0)), Vec3(0.1 * std::sin(s), -0.8 * s, s));
  }
  return poses;
}

// A drone in a z-up world (EuRoC, TUM motion capture) looking along +x:
// image down is world -z. It climbs 6 m while flying 5 m along x and 1 m
// along y: the spread picks x/z; the ground plane is x/y.
std::vector<SE3> climbing_drone(const Vec3& camera_down_in_world) {
  const Vec3 forward(1, 0, 0);
  const Mat3 R = from_columns(camera_down_in_world.cross(forward), camera_down_in_world, forward);
  std::vector<SE3> poses;
  for (int i = 0; i < 20; ++i) poses.emplace_back(R, Vec3(0.25 * i, 0.05 * i, 0.3 * i));
  return poses;
}

TEST(PlotView, KittiWorldIsSeenFromAboveAsXZ) {
  const PlotView view = choose_plot_view(kitti_hill_climb());
  EXPECT_EQ(view.up_axis, 1);
  EXPECT_EQ(view.up_sign, -1.0);
  EXPECT_EQ(view.axis_h, 0);
  EXPECT_EQ(view.axis_v, 2);
  EXPECT_EQ(view.sign_h, 1.0);  // x right, z up the page: seen from -y, above
}

TEST(PlotView, ZUpWorldIsSeenFromAboveAsXY) {
  const PlotView view = choose_plot_view(climbing_drone(Vec3(0, 0, -1)));
  EXPECT_EQ(view.up_axis, 2);
  EXPECT_EQ(view.up_sign, 1.0);
  EXPECT_EQ(view.axis_h, 0);
  EXPECT_EQ(view.axis_v, 1);
  EXPECT_EQ(view.sign_h, 1.0);
}

TEST(PlotView, ZDownWorldIsMirroredToBeSeenFromAbove) {
  const PlotView view = choose_plot_view(climbing_drone(Vec3(0, 0, 1)));
  EXPECT_EQ(view.up_axis, 2);
  EXPECT_EQ(view.up_sign, -1.0);
  EXPECT_EQ(view.axis_h, 0);
  EXPECT_EQ(view.axis_v, 1);
  EXPECT_EQ(view.sign_h, -1.0);
}

TEST(PlotView, CamerasWithoutACommonDownDirectionUseTheSpread) {
  // Looking straight down while turning: image down sweeps the horizontal plane.
  std::vector<SE3> poses;
  for (int i = 0; i < 24; ++i) {
    const double yaw = 2 * std::numbers::pi * i / 24;
    const Mat3 R = from_columns(Vec3(std::cos(yaw), std::sin(yaw), 0), Vec3(-std::sin(yaw), std::cos(yaw), 0),
                                Vec3(0, 0, 1));
    poses.emplace_back(R, Vec3(0.5 * i, 0.01 * i, 0.3 * i));
  }
  const PlotView view = choose_plot_view(poses);
  EXPECT_EQ(view.up_axis, -1);
  EXPECT_EQ(view.axis_h, 0);  // x and z spread most
  EXPECT_EQ(view.axis_v, 2);
  EXPECT_EQ(view.sign_h, 1.0);
}

TEST(PlotView, SvgNamesItsAxesAndTheView) {
  test::ScratchDir dir("eval");
  const std::vector<SE3> gt = kitti_hill_climb();
  PosePairs pairs;
  for (std::size_t i = 0; i < gt.size(); ++i) {
    pairs.t_ns.push_back(static_cast<TimeNs>(i));
    pairs.gt.push_back(gt[i]);
    pairs.est.push_back(gt[i]);
  }
  ASSERT_TRUE(write_trajectory_svg(dir / "hill.svg", pairs, Sim3{}, "hill").ok());
  const std::string svg = test::read_text(dir / "hill.svg");
  EXPECT_NE(svg.find(">x [m] &#8594;</text>"), std::string::npos) << svg;
  EXPECT_NE(svg.find(">z [m] &#8594;</text>"), std::string::npos) << svg;
  EXPECT_NE(svg.find("top view, up: -y"), std::string::npos) << svg;
}

}  // namespace
}  // namespace uno
