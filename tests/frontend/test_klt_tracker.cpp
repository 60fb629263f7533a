#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <vector>

#include "frontend/image_pyramid.hpp"
#include "frontend/klt_tracker.hpp"
#include "synthetic_images.hpp"

namespace uno {
namespace {

constexpr int kWidth = 320;
constexpr int kHeight = 240;
constexpr int kLevels = 4;
constexpr float kAccuracyPx = 0.05f;
constexpr float kMedianAccuracyPx = 0.02f;

struct Pair {
  ImagePyramid prev;
  ImagePyramid cur;
};

void build_pair(Pair& pair, const Image& prev, const Image& cur, int levels = kLevels) {
  ASSERT_TRUE(pair.prev.configure(prev.width(), prev.height(), levels).ok());
  ASSERT_TRUE(pair.cur.configure(cur.width(), cur.height(), levels).ok());
  pair.prev.build(prev.view());
  pair.cur.build(cur.view());
}

std::vector<Vec2f> grid_points(int margin_px, int step_px) {
  std::vector<Vec2f> points;
  for (int y = margin_px; y < kHeight - margin_px; y += step_px)
    for (int x = margin_px; x < kWidth - margin_px; x += step_px) points.emplace_back(x + 0.25f, y + 0.5f);
  return points;
}

struct Tracked {
  std::vector<Vec2f> uv;
  std::vector<TrackStatus> status;
};

Tracked run(KltTracker& klt, const Pair& pair, const std::vector<Vec2f>& prev_uv, const Vec2f& guess_shift) {
  Tracked t;
  for (const Vec2f& p : prev_uv) t.uv.push_back(p + guess_shift);
  t.status.assign(prev_uv.size(), TrackStatus::kLost);
  klt.track(pair.prev, pair.cur, prev_uv, t.uv, t.status);
  return t;
}

KltTracker make_tracker(const KltParams& params = {}) {
  KltTracker klt;
  EXPECT_TRUE(klt.configure(1024, params).ok());
  return klt;
}

// Every point tracked, none off by kAccuracyPx, the median well below
// (the u8 rounding noise alone gives ~0.01 px).
void expect_shift(const Tracked& t, const std::vector<Vec2f>& prev_uv, const Vec2f& shift) {
  std::vector<float> errors;
  for (std::size_t i = 0; i < prev_uv.size(); ++i) {
    ASSERT_EQ(t.status[i], TrackStatus::kTracked) << "point " << prev_uv[i].transpose();
    errors.push_back((t.uv[i] - (prev_uv[i] + shift)).norm());
  }
  std::sort(errors.begin(), errors.end());
  EXPECT_LT(errors.back(), kAccuracyPx);
  EXPECT_LT(errors[errors.size() / 2], kMedianAccuracyPx);
}

// Grid points whose shifted position keeps the whole patch inside the image.
std::vector<Vec2f> points_staying_inside(const Vec2f& shift, int margin_px, int step_px) {
  std::vector<Vec2f> points;
  for (const Vec2f& p : grid_points(margin_px, step_px)) {
    const Vec2f q = p + shift;
    if (q.x() > margin_px && q.y() > margin_px && q.x() < kWidth - margin_px && q.y() < kHeight - margin_px)
      points.push_back(p);
  }
  return points;
}

class KltShift : public ::testing::TestWithParam<Vec2f> {};

TEST_P(KltShift, SubPixelAccuracyOnSmoothTexture) {
  const Vec2f shift = GetParam();
  const test::SmoothTexture texture(42);
  Pair pair;
  build_pair(pair, texture.render(kWidth, kHeight), texture.render(kWidth, kHeight, shift.x(), shift.y()));
  KltTracker klt = make_tracker();
  const std::vector<Vec2f> points = points_staying_inside(shift, 24, 24);
  ASSERT_GT(points.size(), 60u);
  const Tracked t = run(klt, pair, points, Vec2f::Zero());
  expect_shift(t, points, shift);
  for (std::size_t i = 0; i < points.size(); ++i) {
    EXPECT_LT(klt.info()[i].fb_error_px, 2.0f * kAccuracyPx);
    EXPECT_TRUE(klt.info()[i].converged);
  }
}

INSTANTIATE_TEST_SUITE_P(Shifts, KltShift,
                         ::testing::Values(Vec2f(2.3f, -1.7f), Vec2f(12.6f, 8.4f), Vec2f(-0.35f, 0.8f),
                                           Vec2f(-21.2f, 14.9f), Vec2f(1.5f, 0.5f)));

TEST(KltTracker, UsesTheInitialGuessForLargeMotion) {
  // 60 px is beyond what 4 levels capture from a zero guess; a motion
  // prediction 3 px off brings it back.
  const Vec2f shift(60.4f, -30.3f);
  const test::SmoothTexture texture(42);
  Pair pair;
  build_pair(pair, texture.render(kWidth, kHeight), texture.render(kWidth, kHeight, shift.x(), shift.y()));
  KltTracker klt = make_tracker();
  const std::vector<Vec2f> points = points_staying_inside(shift, 24, 24);
  ASSERT_GT(points.size(), 30u);
  expect_shift(run(klt, pair, points, shift + Vec2f(-2.0f, 2.0f)), points, shift);
}

TEST(KltTracker, BrightnessOffsetStillTracks) {
  const Vec2f shift(3.4f, 1.2f);
  const test::SmoothTexture texture(42);
  Pair pair;
  // +20 grey levels (well inside [0, 255] for this texture).
  build_pair(pair, texture.render(kWidth, kHeight), texture.render(kWidth, kHeight, shift.x(), shift.y(), 20.0));
  KltTracker klt = make_tracker();
  const std::vector<Vec2f> points = points_staying_inside(shift, 24, 24);
  expect_shift(run(klt, pair, points, Vec2f::Zero()), points, shift);
  // Without the offset term the same pair is biased or fails.
  KltParams no_offset;
  no_offset.compensate_offset = false;
  KltTracker plain = make_tracker(no_offset);
  const Tracked t = run(plain, pair, points, Vec2f::Zero());
  float worst = 0.0f;
  for (std::size_t i = 0; i < points.size(); ++i) {
    worst = std::max(worst, t.status[i] == TrackStatus::kTracked ? (t.uv[i] - (points[i] + shift)).norm() : 1e9f);
  }
  EXPECT_GT(worst, kAccuracyPx);
}

TEST(KltTracker, ForwardBackwardRejectsAChangedPatch) {
  const Vec2f shift(1.5f, 0.5f);
  const test::SmoothTexture texture(42);
  const test::SmoothTexture occluder(43);
  Image cur = texture.render(kWidth, kHeight, shift.x(), shift.y());
  // An object with other texture now covers [120, 200) x [80, 160).
  const Image other = occluder.render(kWidth, kHeight);
  for (int y = 80; y < 160; ++y)
    for (int x = 120; x < 200; ++x) cur.at(x, y) = other.at(x, y);
  Pair pair;
  build_pair(pair, texture.render(kWidth, kHeight), cur);
  KltTracker klt = make_tracker();
  const std::vector<Vec2f> points = grid_points(16, 8);
  const Tracked t = run(klt, pair, points, Vec2f::Zero());
  int inside = 0;
  int inside_rejected = 0;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Vec2f& p = points[i];
    const bool well_inside = p.x() > 132 && p.x() < 188 && p.y() > 92 && p.y() < 148;
    const bool well_outside = p.x() < 90 || p.x() > 230 || p.y() < 50 || p.y() > 190;
    if (well_inside) {
      ++inside;
      if (t.status[i] != TrackStatus::kTracked) ++inside_rejected;
    }
    if (well_outside) {
      // ~900 points: the accuracy tail is the tests above' business.
      EXPECT_EQ(t.status[i], TrackStatus::kTracked) << p.transpose();
      EXPECT_LT((t.uv[i] - (p + shift)).norm(), 2.0f * kAccuracyPx) << p.transpose();
    }
  }
  ASSERT_GT(inside, 30);
  EXPECT_GE(inside_rejected, inside * 9 / 10) << inside_rejected << " of " << inside;
}

TEST(KltTracker, OutOfImage) {
  const Vec2f shift(15.0f, 0.0f);
  const test::SmoothTexture texture(5);
  Pair pair;
  build_pair(pair, texture.render(kWidth, kHeight), texture.render(kWidth, kHeight, shift.x(), shift.y()));
  KltTracker klt = make_tracker();
  const std::vector<Vec2f> points = {Vec2f(310.0f, 120.0f),   // moves to x = 325 > 319
                                     Vec2f(-1.0f, 50.0f),     // starts outside
                                     Vec2f(100.0f, 100.0f),   // fine
                                     Vec2f(100.0f, 100.0f)};  // guess far outside
  std::vector<Vec2f> cur = {Vec2f(310.0f, 120.0f), Vec2f(-1.0f, 50.0f), Vec2f(100.0f, 100.0f),
                            Vec2f(5000.0f, -300.0f)};
  std::vector<TrackStatus> status(points.size(), TrackStatus::kTracked);
  klt.track(pair.prev, pair.cur, points, cur, status);
  EXPECT_EQ(status[0], TrackStatus::kOutOfImage);
  EXPECT_EQ(status[1], TrackStatus::kOutOfImage);
  EXPECT_EQ(cur[1], Vec2f(-1.0f, 50.0f));  // untouched guess
  EXPECT_EQ(status[2], TrackStatus::kTracked);
  EXPECT_LT((cur[2] - Vec2f(115.0f, 100.0f)).norm(), kAccuracyPx);
  EXPECT_EQ(status[3], TrackStatus::kOutOfImage);
}

TEST(KltTracker, TexturelessAndAperturePatchesAreLost) {
  // Flat: no gradient at all. Ramp: gradient in x only (aperture problem),
  // so the structure tensor is singular.
  Image ramp(kWidth, kHeight);
  for (int y = 0; y < kHeight; ++y)
    for (int x = 0; x < kWidth; ++x) ramp.at(x, y) = static_cast<std::uint8_t>(20 + x / 2);
  for (const Image& image : {test::constant_image(kWidth, kHeight, 90), ramp}) {
    Pair pair;
    build_pair(pair, image, image);
    KltTracker klt = make_tracker();
    const std::vector<Vec2f> points = grid_points(40, 40);
    const Tracked t = run(klt, pair, points, Vec2f::Zero());
    for (std::size_t i = 0; i < points.size(); ++i) {
      EXPECT_EQ(t.status[i], TrackStatus::kLost) << points[i].transpose();
      EXPECT_LT(klt.info()[i].min_eigen_grey2, klt.params().min_eigen_grey2);
    }
  }
}

TEST(KltTracker, BitIdenticalRepeats) {
  const test::SmoothTexture texture(77);
  Pair pair;
  build_pair(pair, texture.render(kWidth, kHeight), texture.render(kWidth, kHeight, 4.77, -2.13, 3.0));
  KltTracker a = make_tracker();
  KltTracker b = make_tracker();
  const std::vector<Vec2f> points = grid_points(10, 13);
  const Tracked first = run(a, pair, points, Vec2f(1.0f, 0.0f));
  const Tracked second = run(a, pair, points, Vec2f(1.0f, 0.0f));
  const Tracked third = run(b, pair, points, Vec2f(1.0f, 0.0f));
  ASSERT_EQ(first.uv.size(), points.size());
  EXPECT_EQ(0, std::memcmp(first.uv.data(), second.uv.data(), points.size() * sizeof(Vec2f)));
  EXPECT_EQ(0, std::memcmp(first.uv.data(), third.uv.data(), points.size() * sizeof(Vec2f)));
  EXPECT_EQ(first.status, third.status);
}

TEST(KltTracker, ConfigureRejectsBadParameters) {
  KltTracker klt;
  KltParams params;
  EXPECT_FALSE(klt.configure(0, params).ok());
  params.window_half = kMaxKltWindowHalf + 1;
  EXPECT_FALSE(klt.configure(100, params).ok());
  params = KltParams{};
  params.max_iterations = 0;
  EXPECT_FALSE(klt.configure(100, params).ok());
  params = KltParams{};
  params.epsilon_px = 0.0f;
  EXPECT_FALSE(klt.configure(100, params).ok());
  EXPECT_TRUE(klt.configure(100, KltParams{}).ok());
}

}  // namespace
}  // namespace uno
