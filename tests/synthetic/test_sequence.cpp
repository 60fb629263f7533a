// SyntheticSequence as a FrameSource: configuration, determinism (pinned
// frame hashes), and agreement of images, depth and ground truth.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include <gtest/gtest.h>

#include "support/synthetic_config.hpp"
#include "synthetic_test_util.hpp"
#include "uno/tools/synthetic.hpp"

namespace uno {
namespace {

using test::default_sequence;
using test::fnv1a;
using test::kAllProfiles;

TEST(SyntheticSequence, ProfileNamesRoundTrip) {
  for (MotionProfile p : kAllProfiles) {
    auto parsed = parse_motion_profile(to_string(p));
    ASSERT_TRUE(parsed.ok());
    EXPECT_EQ(*parsed, p);
  }
  const auto bad = parse_motion_profile("boat");
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().code, ErrorCode::kUsage);
  EXPECT_NE(bad.error().message.find("boat"), std::string::npos);
}

TEST(SyntheticSequence, RejectsBadConfigurations) {
  auto expect_usage = [](const SyntheticConfig& c, const char* what) {
    const auto r = SyntheticSequence::create(c);
    ASSERT_FALSE(r.ok()) << what;
    EXPECT_EQ(r.error().code, ErrorCode::kUsage) << what;
  };
  SyntheticConfig c;
  c.frames = -1;
  expect_usage(c, "negative frames");
  c.frames = max_frame_count(MotionProfile::kCar) + 1;
  expect_usage(c, "too many frames");
  c = SyntheticConfig{};
  c.width = 8;
  expect_usage(c, "tiny image");
  c = SyntheticConfig{};
  c.fx = -100.0;
  expect_usage(c, "negative focal length");
  c.fx = std::nan("");
  expect_usage(c, "NaN focal length");
}

TEST(SyntheticSequence, DefaultsAndDescription) {
  for (MotionProfile p : kAllProfiles) {
    SyntheticSequence& seq = default_sequence(p);
    EXPECT_EQ(seq.mode(), SourceMode::kReplay);
    ASSERT_TRUE(seq.frame_count().has_value());
    EXPECT_EQ(*seq.frame_count(), static_cast<std::uint64_t>(default_frame_count(p)));
    EXPECT_EQ(seq.groundtruth().size(), *seq.frame_count());
    EXPECT_EQ(seq.config().frames, default_frame_count(p));
    const CameraIntrinsics& k = seq.camera().intrinsics();
    EXPECT_EQ(k.type, CameraModelType::kPinhole);
    EXPECT_EQ(k.fx, 500.0);
    EXPECT_EQ(k.fy, 500.0);
    EXPECT_EQ(k.cx, 319.5);
    EXPECT_EQ(k.cy, 239.5);
    EXPECT_EQ(k.width, 640);
    EXPECT_EQ(k.height, 480);
  }
  EXPECT_EQ(default_sequence(MotionProfile::kCar).describe(), "synthetic car 640x480 seed 1");
  EXPECT_EQ(default_sequence(MotionProfile::kHandheld).describe(), "synthetic handheld 640x480 seed 1");
}

TEST(SyntheticSequence, FocalLengthScalesWithWidth) {
  const SyntheticConfig c = test::synthetic_config(MotionProfile::kDrone, 2, 320, 240);
  auto seq = SyntheticSequence::create(c);
  ASSERT_TRUE(seq.ok());
  EXPECT_EQ((*seq)->camera().intrinsics().fx, 250.0);
  EXPECT_EQ((*seq)->camera().intrinsics().cx, 159.5);
  EXPECT_EQ((*seq)->describe(), "synthetic drone 320x240 seed 1");
  EXPECT_TRUE((*seq)->depth_m().empty());  // render_depth is off
}

TEST(SyntheticSequence, NextIteratesEveryFrameThenEnds) {
  const SyntheticConfig c = test::synthetic_config(MotionProfile::kHandheld, 4, 96, 72);
  auto created = SyntheticSequence::create(c);
  ASSERT_TRUE(created.ok());
  SyntheticSequence& seq = **created;
  std::vector<std::uint64_t> hashes;
  for (std::uint64_t i = 0; i < 4; ++i) {
    auto next = seq.next();
    ASSERT_TRUE(next.ok());
    ASSERT_TRUE(next->has_value());
    const Frame& f = **next;
    EXPECT_EQ(f.index, i);
    EXPECT_EQ(f.t_ns, seq.groundtruth()[i].t_ns);
    EXPECT_EQ(f.image.width, 96);
    EXPECT_EQ(f.image.height, 72);
    hashes.push_back(fnv1a(f.image));
  }
  auto end = seq.next();
  ASSERT_TRUE(end.ok());
  EXPECT_FALSE(end->has_value());
  // Random access renders the same frames and does not disturb next().
  for (std::uint64_t i = 0; i < 4; ++i) {
    auto f = seq.render_frame(i);
    ASSERT_TRUE(f.ok());
    EXPECT_EQ(fnv1a(f->image), hashes[i]);
  }
  EXPECT_NE(hashes[0], hashes[3]);
  EXPECT_FALSE(seq.render_frame(4).ok());
}

// Pinned FNV-1a hashes of frames 0 and 10 of the default sequences. They
// change only if the generator changes (then re-pin, and say why in the
// commit); a change on one platform alone is a determinism bug.
struct Pin {
  MotionProfile profile;
  std::uint64_t frame0, frame10;
};
constexpr Pin kPins[] = {
    {MotionProfile::kCar, 0x108adfce9ec48392ULL, 0x81e6fe4e20d128e1ULL},
    {MotionProfile::kDrone, 0xe0bbc14e25392449ULL, 0xa938fb7ff25a2875ULL},
    {MotionProfile::kHandheld, 0x37995814947da796ULL, 0xe38f288093f748f9ULL},
};

TEST(SyntheticSequence, FramesMatchPinnedHashes) {
  for (const Pin& pin : kPins) {
    SyntheticSequence& seq = default_sequence(pin.profile);
    auto f0 = seq.render_frame(0);
    ASSERT_TRUE(f0.ok());
    const std::uint64_t h0 = fnv1a(f0->image);
    auto f10 = seq.render_frame(10);
    ASSERT_TRUE(f10.ok());
    const std::uint64_t h10 = fnv1a(f10->image);
    EXPECT_EQ(h0, pin.frame0) << to_string(pin.profile) << " frame 0: 0x" << std::hex << h0;
    EXPECT_EQ(h10, pin.frame10) << to_string(pin.profile) << " frame 10: 0x" << std::hex << h10;
  }
}

TEST(SyntheticSequence, IndependentInstancesRenderIdenticalBytes) {
  for (MotionProfile p : kAllProfiles) {
    SyntheticConfig c;
    c.profile = p;
    c.frames = 30;  // a shorter drive sees the same scene as the default one
    auto other = SyntheticSequence::create(c);
    ASSERT_TRUE(other.ok());
    SyntheticSequence& ref = default_sequence(p);
    for (std::uint64_t i : {0u, 10u, 29u}) {
      auto a = ref.render_frame(i);
      ASSERT_TRUE(a.ok());
      const std::vector<std::uint8_t> bytes_a(a->image.data, a->image.data + a->image.width * a->image.height);
      auto b = (*other)->render_frame(i);
      ASSERT_TRUE(b.ok());
      ASSERT_TRUE(std::equal(bytes_a.begin(), bytes_a.end(), b->image.data)) << to_string(p) << " frame " << i;
    }
  }
}

TEST(SyntheticSequence, SeedChangesTheScene) {
  SyntheticConfig c = test::synthetic_config(MotionProfile::kDrone, 1, 160, 120);
  auto a = SyntheticSequence::create(c);
  c.seed = 2;
  auto b = SyntheticSequence::create(c);
  ASSERT_TRUE(a.ok() && b.ok());
  auto fa = (*a)->render_frame(0);
  const std::uint64_t ha = fnv1a(fa->image);
  auto fb = (*b)->render_frame(0);
  EXPECT_NE(ha, fnv1a(fb->image));
  // Same trajectory: the seed is the scene's, not the motion's.
  EXPECT_EQ((*a)->groundtruth()[0].T_world_cam.matrix(), (*b)->groundtruth()[0].T_world_cam.matrix());
}

// Mean absolute gradient (|dx| + |dy|) over a cell.
double cell_gradient(const ImageView& im, int x0, int y0, int x1, int y1) {
  double sum = 0.0;
  int n = 0;
  for (int y = y0; y < y1 - 1; ++y) {
    for (int x = x0; x < x1 - 1; ++x, ++n) {
      sum += std::abs(im.at(x + 1, y) - im.at(x, y)) + std::abs(im.at(x, y + 1) - im.at(x, y));
    }
  }
  return sum / n;
}

TEST(SyntheticSequence, FramesAreTexturedAlmostEverywhere) {
  // 8 x 6 cells of 80 x 80 px; the street's sky may take a few.
  constexpr int kCellsX = 8, kCellsY = 6;
  constexpr double kMinGradient = 4.0;
  for (MotionProfile p : kAllProfiles) {
    SyntheticSequence& seq = default_sequence(p);
    const int last = static_cast<int>(*seq.frame_count()) - 1;
    for (int i : {0, last / 2, last}) {
      auto f = seq.render_frame(static_cast<std::uint64_t>(i));
      ASSERT_TRUE(f.ok());
      int textured = 0;
      for (int cy = 0; cy < kCellsY; ++cy) {
        for (int cx = 0; cx < kCellsX; ++cx) {
          const int x0 = cx * 80, y0 = cy * 80;
          textured += cell_gradient(f->image, x0, y0, x0 + 80, y0 + 80) > kMinGradient;
        }
      }
      const int required = p == MotionProfile::kCar ? 42 : 46;  // of 48
      EXPECT_GE(textured, required) << to_string(p) << " frame " << i;
    }
  }
}

// Pixel -> camera-frame point at the given depth (z).
Vec3 backproject(const CameraIntrinsics& k, double u, double v, double depth) {
  return Vec3((u - k.cx) / k.fx * depth, (v - k.cy) / k.fy * depth, depth);
}

TEST(SyntheticSequence, RoadDepthIsTheRayPlaneDistance) {
  SyntheticSequence& seq = default_sequence(MotionProfile::kCar);
  const CameraIntrinsics& k = seq.camera().intrinsics();
  for (std::uint64_t i : {5u, 60u}) {
    ASSERT_TRUE(seq.render_frame(i).ok());
    const SE3& T = seq.groundtruth()[i].T_world_cam;
    const std::span<const float> depth = seq.depth_m();
    // The bottom centre of the image sees the road (y = 1.6) 3-6 m ahead.
    for (int v = 440; v < 480; v += 3) {
      for (int u = 220; u < 420; u += 5) {
        const Vec3 d_w = T.rotation() * backproject(k, u, v, 1.0);
        const double lambda = (1.6 - T.translation().y()) / d_w.y();
        ASSERT_GT(lambda, 2.0);
        ASSERT_NEAR(depth[static_cast<std::size_t>(v * k.width + u)], lambda, 1e-5 * lambda) << u << "," << v;
      }
    }
  }
}

TEST(SyntheticSequence, ProjectedScenePointLandsOnItsDepth) {
  // A road point 9 m ahead and 1 m to the left of the camera of frame 40,
  // seen from frames 38..41: projected with the ground-truth pose, the
  // rendered depth at that pixel matches the point's depth.
  SyntheticSequence& seq = default_sequence(MotionProfile::kCar);
  const Camera& camera = seq.camera();
  const SE3& T40 = seq.groundtruth()[40].T_world_cam;
  Vec3 p_w = T40 * Vec3(-1.0, 0.0, 9.0);
  p_w.y() = 1.6;
  for (std::uint64_t i = 38; i <= 41; ++i) {
    ASSERT_TRUE(seq.render_frame(i).ok());
    const SE3& T = seq.groundtruth()[i].T_world_cam;
    const Vec3 p_c = T.inverse() * p_w;
    Vec2 uv;
    ASSERT_TRUE(camera.project(p_c, &uv));
    ASSERT_TRUE(camera.in_image(uv, 1.0));
    const int u = static_cast<int>(std::lround(uv.x())), v = static_cast<int>(std::lround(uv.y()));
    const float d = seq.depth_m()[static_cast<std::size_t>(v * camera.width() + u)];
    // Within half a pixel of the point the road's depth changes by
    // ~z^2 / (fx * h) per pixel.
    const double slack = 0.5 * p_c.z() * p_c.z() / (camera.intrinsics().fx * 1.6) + 1e-3;
    EXPECT_NEAR(d, p_c.z(), slack) << "frame " << i;
  }
}

// Warps frame a into frame b through depth and ground truth and returns
// the median absolute intensity difference over co-visible pixels.
double median_warp_error(SyntheticSequence& seq, std::uint64_t a, std::uint64_t b, const SE3& T_b_error) {
  const CameraIntrinsics& k = seq.camera().intrinsics();
  auto fa = seq.render_frame(a);
  EXPECT_TRUE(fa.ok());
  const std::vector<std::uint8_t> img_a(fa->image.data, fa->image.data + k.width * k.height);
  const std::vector<float> depth_a(seq.depth_m().begin(), seq.depth_m().end());
  auto fb = seq.render_frame(b);
  EXPECT_TRUE(fb.ok());
  const ImageView img_b = fb->image;
  const std::span<const float> depth_b = seq.depth_m();
  const SE3 T_b_a = (seq.groundtruth()[b].T_world_cam * T_b_error).inverse() * seq.groundtruth()[a].T_world_cam;
  std::vector<double> errors;
  for (int v = 4; v < k.height - 4; v += 6) {
    for (int u = 4; u < k.width - 4; u += 6) {
      const float z = depth_a[static_cast<std::size_t>(v * k.width + u)];
      if (!(z > 0.0f)) continue;
      const Vec3 p_b = T_b_a * backproject(k, u, v, z);
      if (p_b.z() <= 0.1) continue;
      const double ub = k.fx * p_b.x() / p_b.z() + k.cx, vb = k.fy * p_b.y() / p_b.z() + k.cy;
      if (ub < 2 || vb < 2 || ub > k.width - 3 || vb > k.height - 3) continue;
      // Visible in b: the surface there is the same one (not occluded).
      const float zb = depth_b[static_cast<std::size_t>(std::lround(vb) * k.width + std::lround(ub))];
      if (std::abs(zb - p_b.z()) > 0.02 * p_b.z()) continue;
      errors.push_back(std::abs(img_a[static_cast<std::size_t>(v * k.width + u)] - test::sample_bilinear(img_b, ub, vb)));
    }
  }
  EXPECT_GT(errors.size(), 2000u);
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  return errors[errors.size() / 2];
}

TEST(SyntheticSequence, ConsecutiveFramesAgreeThroughDepthAndGroundTruth) {
  // Photometric consistency: the texture is glued to the scene, and images,
  // depth and poses describe the same world. A pose error of half a degree
  // makes the warp visibly worse.
  for (MotionProfile p : kAllProfiles) {
    SyntheticSequence& seq = default_sequence(p);
    const double exact = median_warp_error(seq, 20, 21, SE3());
    const SE3 tilt(so3_exp(Vec3(0.0, 0.5 * 3.14159265358979 / 180.0, 0.0)), Vec3::Zero());
    const double wrong = median_warp_error(seq, 20, 21, tilt);
    EXPECT_LT(exact, 2.0) << to_string(p);
    EXPECT_GT(wrong, 2.0 * exact + 2.0) << to_string(p);
  }
}

}  // namespace
}  // namespace uno
