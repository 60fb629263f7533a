#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <set>
#include <vector>

#include "frontend/corner_detector.hpp"
#include "synthetic_images.hpp"

namespace uno {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr int kSquarePx = 16;
// Squares start at x, y = 8 + 16 k: a vertex at 7.5 + 16 k, the middle of
// every 16 px cell.
constexpr int kOrigin = 8;

float distance_to_checker_vertex(const Vec2f& uv) {
  auto axis = [](float v) {
    const float k = std::round((v - (kOrigin - 0.5f)) / kSquarePx);
    return v - (kOrigin - 0.5f + k * kSquarePx);
  };
  return std::hypot(axis(uv.x()), axis(uv.y()));
}

std::vector<Corner> detect(CornerDetector& detector, const Image& image, std::span<const Vec2f> existing = {},
                           std::size_t capacity = 4096) {
  std::vector<Corner> out(capacity);
  out.resize(static_cast<std::size_t>(detector.detect(image.view(), existing, out)));
  return out;
}

TEST(CornerDetector, FindsEveryCheckerboardVertexWithinOnePixel) {
  const Image image = test::checkerboard(kWidth, kHeight, kSquarePx, kOrigin);
  CornerDetector detector;
  ASSERT_TRUE(detector.configure(kWidth, kHeight, kSquarePx, 4).ok());
  const std::vector<Corner> corners = detect(detector, image);
  // One vertex per cell, all cells inside the border.
  EXPECT_EQ(corners.size(), static_cast<std::size_t>((kWidth / kSquarePx) * (kHeight / kSquarePx)));
  for (const Corner& c : corners) {
    EXPECT_LE(distance_to_checker_vertex(c.uv_px), 1.0f) << c.uv_px.transpose();
    EXPECT_GE(c.score, static_cast<std::int32_t>(detector.params().min_score_grey2 * kCornerScorePerGrey2));
  }
}

TEST(CornerDetector, FindsRectangleCornersWithinOnePixel) {
  Image image = test::constant_image(kWidth, kHeight, 30);
  test::fill_rect(image, 40, 40, 90, 70, 220);
  test::fill_rect(image, 150, 120, 230, 200, 220);
  const std::array<Vec2f, 8> vertices = {Vec2f(39.5f, 39.5f),  Vec2f(89.5f, 39.5f),   Vec2f(39.5f, 69.5f),
                                         Vec2f(89.5f, 69.5f),  Vec2f(149.5f, 119.5f), Vec2f(229.5f, 119.5f),
                                         Vec2f(149.5f, 199.5f), Vec2f(229.5f, 199.5f)};
  CornerDetector detector;
  ASSERT_TRUE(detector.configure(kWidth, kHeight, 32, 8).ok());
  const std::vector<Corner> corners = detect(detector, image);
  ASSERT_EQ(corners.size(), vertices.size());
  for (const Vec2f& v : vertices) {
    float best = 1e9f;
    for (const Corner& c : corners) best = std::min(best, (c.uv_px - v).norm());
    EXPECT_LE(best, 1.0f) << "vertex " << v.transpose();
  }
}

TEST(CornerDetector, AtMostOneCornerPerCellAndSortedByScore) {
  const test::SmoothTexture texture(7);
  const Image image = texture.render(kWidth, kHeight);
  CornerDetector detector;
  ASSERT_TRUE(detector.configure(kWidth, kHeight, 20, 6).ok());
  const std::vector<Corner> corners = detect(detector, image);
  ASSERT_GT(corners.size(), 100u);  // 16 x 12 cells of rich texture
  std::set<int> cells;
  for (std::size_t i = 0; i < corners.size(); ++i) {
    const Vec2f& uv = corners[i].uv_px;
    EXPECT_TRUE(cells.insert(static_cast<int>(uv.y()) / 20 * 100 + static_cast<int>(uv.x()) / 20).second)
        << "two corners in the cell of " << uv.transpose();
    EXPECT_GE(uv.x(), 6.0f);
    EXPECT_LT(uv.x(), kWidth - 6.0f);
    if (i > 0) {
      EXPECT_GE(corners[i - 1].score, corners[i].score);
    }
    for (std::size_t j = 0; j < i; ++j) EXPECT_GT((corners[j].uv_px - uv).norm(), detector.params().min_distance_px);
  }
}

TEST(CornerDetector, RespectsExistingPoints) {
  const Image image = test::checkerboard(kWidth, kHeight, kSquarePx, kOrigin);
  CornerParams params;
  params.min_distance_px = 20.0f;  // more than one square: blocks the neighbouring vertices too
  CornerDetector detector;
  ASSERT_TRUE(detector.configure(kWidth, kHeight, kSquarePx, 4, params).ok());
  const std::vector<Vec2f> existing = {Vec2f(100.0f, 100.0f), Vec2f(250.3f, 30.7f), Vec2f(-5.0f, 3.0f)};
  const std::vector<Corner> corners = detect(detector, image, existing);
  ASSERT_FALSE(corners.empty());
  for (const Corner& c : corners) {
    for (const Vec2f& e : existing) {
      EXPECT_GT((c.uv_px - e).norm(), params.min_distance_px) << c.uv_px.transpose();
      const bool same_cell = static_cast<int>(c.uv_px.x()) / kSquarePx == static_cast<int>(e.x()) / kSquarePx &&
                             static_cast<int>(c.uv_px.y()) / kSquarePx == static_cast<int>(e.y()) / kSquarePx;
      EXPECT_FALSE(same_cell && e.x() >= 0.0f);
    }
  }
  // Vertices 16 px from (100, 100) and the one at (103.5, 103.5) are gone;
  // the 4 m beyond 20 px remain: 300 minus the blocked disk of each point.
  const std::vector<Corner> free_corners = detect(detector, image);
  EXPECT_LT(corners.size(), free_corners.size());
  EXPECT_GE(corners.size(), free_corners.size() - 20);
}

TEST(CornerDetector, DeterministicAcrossRunsAndInstances) {
  const test::SmoothTexture texture(11);
  const Image image = texture.render(kWidth, kHeight);
  const std::vector<Vec2f> existing = {Vec2f(50.5f, 60.25f), Vec2f(200.0f, 100.0f)};
  CornerDetector a;
  CornerDetector b;
  ASSERT_TRUE(a.configure(kWidth, kHeight, 24, 8).ok());
  ASSERT_TRUE(b.configure(kWidth, kHeight, 24, 8).ok());
  const std::vector<Corner> first = detect(a, image, existing);
  const std::vector<Corner> second = detect(a, image, existing);
  const std::vector<Corner> third = detect(b, image, existing);
  ASSERT_EQ(first.size(), second.size());
  ASSERT_EQ(first.size(), third.size());
  for (std::size_t i = 0; i < first.size(); ++i) {
    EXPECT_EQ(first[i].uv_px, second[i].uv_px);
    EXPECT_EQ(first[i].score, second[i].score);
    EXPECT_EQ(first[i].uv_px, third[i].uv_px);
  }
}

TEST(CornerDetector, ShortOutputKeepsTheStrongest) {
  const test::SmoothTexture texture(5);
  const Image image = texture.render(kWidth, kHeight);
  CornerDetector detector;
  ASSERT_TRUE(detector.configure(kWidth, kHeight, 32, 8).ok());
  const std::vector<Corner> all = detect(detector, image);
  const std::vector<Corner> few = detect(detector, image, {}, 10);
  ASSERT_EQ(few.size(), 10u);
  for (std::size_t i = 0; i < few.size(); ++i) EXPECT_EQ(few[i].uv_px, all[i].uv_px);
}

TEST(CornerDetector, LowContrastCellsKeepTheirBestCorner) {
  // A strong rectangle on the left, a faint one (20 grey levels) on the
  // right: a threshold relative to the image's best corner would drop the
  // faint corners, the per-cell floor keeps them.
  Image image = test::constant_image(kWidth, kHeight, 100);
  test::fill_rect(image, 40, 40, 90, 90, 250);
  test::fill_rect(image, 200, 40, 250, 90, 120);
  CornerDetector detector;
  ASSERT_TRUE(detector.configure(kWidth, kHeight, 32, 8).ok());
  const std::vector<Corner> corners = detect(detector, image);
  int faint = 0;
  int strong = 0;
  for (const Corner& c : corners) (c.uv_px.x() > 160 ? faint : strong)++;
  EXPECT_EQ(strong, 4);
  EXPECT_EQ(faint, 4);
  // A flat image has no corner at all.
  EXPECT_TRUE(detect(detector, test::constant_image(kWidth, kHeight, 100)).empty());
}

TEST(CornerDetector, ConfigureRejectsBadArguments) {
  CornerDetector detector;
  EXPECT_FALSE(detector.configure(kMaxImageWidth + 1, 480, 32, 8).ok());
  EXPECT_FALSE(detector.configure(640, 480, 2, 8).ok());
  EXPECT_FALSE(detector.configure(640, 480, 32, kMinCornerBorderPx - 1).ok());
  CornerParams bad;
  bad.min_distance_px = -1.0f;
  EXPECT_FALSE(detector.configure(640, 480, 32, 8, bad).ok());
}

}  // namespace
}  // namespace uno
