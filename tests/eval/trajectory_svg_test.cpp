#include <filesystem>

#include <gtest/gtest.h>

#include "eval_test_util.hpp"
#include "support/test_data.hpp"

namespace uno {
namespace {

using test::ScratchDir;

std::size_t count_of(const std::string& text, const std::string& what) {
  std::size_t n = 0;
  for (std::size_t pos = text.find(what); pos != std::string::npos; pos = text.find(what, pos + 1)) ++n;
  return n;
}

TEST(TrajectorySvg, WritesTwoPolylinesLegendAndEscapedTitle) {
  ScratchDir dir("eval");
  const Trajectory gt = test::random_walk(41, 60, 0, kNsPerSecond);
  const PosePairs pairs = test::pairs_of(gt, gt);
  Sim3 alignment;
  alignment.scale = 1.25;
  ASSERT_TRUE(write_trajectory_svg(dir / "plot.svg", pairs, alignment, "run <1> & \"gt\"").ok());
  const std::string svg = test::read_text(dir / "plot.svg");
  EXPECT_EQ(svg.rfind("<?xml", 0), 0u);
  EXPECT_EQ(count_of(svg, "<polyline"), 2u);
  EXPECT_EQ(count_of(svg, "<svg"), 1u);
  EXPECT_NE(svg.find("</svg>\n"), std::string::npos);
  EXPECT_NE(svg.find("run &lt;1&gt; &amp; &quot;gt&quot;"), std::string::npos);
  EXPECT_EQ(svg.find("<1>"), std::string::npos);
  EXPECT_NE(svg.find("ATE"), std::string::npos);
  EXPECT_NE(svg.find(" m</text>"), std::string::npos);  // scale bar label
  EXPECT_EQ(svg.find("nan"), std::string::npos);
  // Every point of each polyline is drawn: 60 "x,y " pairs per line.
  const std::size_t first = svg.find("points=\"");
  const std::size_t end = svg.find('"', first + 8);
  EXPECT_EQ(count_of(svg.substr(first, end - first), ","), 60u);
}

TEST(TrajectorySvg, StraightLineIsFine) {
  ScratchDir dir("eval");
  PosePairs pairs;
  for (int i = 0; i < 10; ++i) {
    pairs.t_ns.push_back(i);
    pairs.gt.emplace_back(Mat3::Identity(), Vec3(0, 0, i));
    pairs.est.emplace_back(Mat3::Identity(), Vec3(0, 0, i));
  }
  EXPECT_TRUE(write_trajectory_svg(dir / "line.svg", pairs, Sim3{}, "line").ok());
  EXPECT_EQ(count_of(test::read_text(dir / "line.svg"), "<polyline"), 2u);
}

TEST(TrajectorySvg, EmptyOrNonFiniteInputIsAnErrorAndWritesNothing) {
  ScratchDir dir("eval");
  EXPECT_FALSE(write_trajectory_svg(dir / "empty.svg", PosePairs{}, Sim3{}, "empty").ok());
  EXPECT_FALSE(std::filesystem::exists(dir / "empty.svg"));

  PosePairs still;
  for (int i = 0; i < 5; ++i) {
    still.t_ns.push_back(i);
    still.gt.emplace_back(Mat3::Identity(), Vec3(1, 2, 3));
    still.est.emplace_back(Mat3::Identity(), Vec3(1, 2, 3));
  }
  // A single point is drawn as one (uno eval plots a still trajectory).
  ASSERT_TRUE(write_trajectory_svg(dir / "still.svg", still, Sim3{}, "still", "it does not move").ok());
  const std::string svg = test::read_text(dir / "still.svg");
  EXPECT_NE(svg.find("not aligned: it does not move"), std::string::npos);
  EXPECT_EQ(svg.find("nan"), std::string::npos);

  still.est[2].translation().x() = std::nan("");
  still.gt[4].translation().x() = 5;
  EXPECT_FALSE(write_trajectory_svg(dir / "nan.svg", still, Sim3{}, "nan").ok());
  EXPECT_FALSE(std::filesystem::exists(dir / "nan.svg"));
}

}  // namespace
}  // namespace uno
