#include "train/geometric_pairs.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <vector>

#include "core/prng.hpp"
#include "frontend/corner_detector.hpp"
#include "frontend/image_pyramid.hpp"
#include "frontend/klt_tracker.hpp"
#include "geometry/geometric_expert.hpp"
#include "nn/networks/gate_runner.hpp"
#include "vo/vo_params.hpp"

namespace uno::train {
namespace {

// The runtime's defaults (OdometryConfig): corners, pyramid, detection grid.
constexpr int kMaxCorners = 400;
constexpr int kPyramidLevels = 4;
constexpr int kGridCellPx = 32;
constexpr std::uint64_t kRansacSeed = 0x9e0;
// Consecutive training frames have little parallax (a car's 1 m forward at
// 10 Hz: well under the runtime's 0.8 deg initialisation floor, which guards
// triangulation, not the direction). Below this the expert answers with R
// only, and slot 0 then has no translation.
constexpr double kMinParallaxDeg = 0.1;

}  // namespace

struct PairGeometry::State {
  std::optional<Camera> camera;
  std::array<ImagePyramid, 2> pyramids;
  int current = 0;
  bool have_previous = false;
  std::uint64_t pair_index = 0;
  CornerDetector detector;
  KltTracker klt;
  GeometricExpert expert;
  std::vector<Corner> corners;
  std::vector<Vec2f> uv_ref, uv_cur;
  std::vector<TrackStatus> status;
  std::vector<Vec2> xy_ref, xy_cur;
  std::vector<float> flow_px;
  std::vector<std::uint8_t> inliers;

  void fill_pair(GeometricPair* pair);
  int track();
};

PairGeometry::PairGeometry() : state_(std::make_unique<State>()) {}
PairGeometry::~PairGeometry() = default;

Status PairGeometry::configure(const Camera& camera) {
  State& s = *state_;
  s.camera = camera;
  for (auto& p : s.pyramids) UNO_TRY(p.configure(camera.width(), camera.height(), kPyramidLevels));
  UNO_TRY(s.detector.configure(camera.width(), camera.height(), kGridCellPx, kCornerBorderPx));
  UNO_TRY(s.klt.configure(kMaxCorners, KltParams{}));
  ExpertConfig expert;
  expert.max_points = kMaxCorners;
  expert.inlier_threshold_norm = vo_params::kRelativePoseThresholdPx / camera.intrinsics().fx;
  expert.min_parallax_deg = kMinParallaxDeg;
  UNO_TRY(s.expert.configure(expert));
  s.corners.resize(static_cast<std::size_t>(s.detector.cells_x() * s.detector.cells_y()));
  s.inliers.resize(kMaxCorners);
  return ok_status();
}

// Corners of the older frame tracked into the newer one; the normalised
// points of the tracks that survive, and their image motion in px.
int PairGeometry::State::track() {
  const ImagePyramid& prev = pyramids[static_cast<std::size_t>(current ^ 1)];
  const ImagePyramid& cur = pyramids[static_cast<std::size_t>(current)];
  const int found = detector.detect(prev.level(0), {}, corners);
  const int n = std::min(found, kMaxCorners);
  uv_ref.resize(static_cast<std::size_t>(n));
  status.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) uv_ref[static_cast<std::size_t>(i)] = corners[static_cast<std::size_t>(i)].uv_px;
  uv_cur = uv_ref;
  klt.track(prev, cur, uv_ref, uv_cur, status);
  xy_ref.clear();
  xy_cur.clear();
  flow_px.clear();
  for (int i = 0; i < n; ++i) {
    const auto k = static_cast<std::size_t>(i);
    Vec2 a, b;
    if (status[k] != TrackStatus::kTracked || !camera->undistort(uv_ref[k].cast<double>(), &a) ||
        !camera->undistort(uv_cur[k].cast<double>(), &b)) {
      continue;
    }
    xy_ref.push_back(a);
    xy_cur.push_back(b);
    flow_px.push_back((uv_cur[k] - uv_ref[k]).norm());
  }
  return static_cast<int>(xy_ref.size());
}

void PairGeometry::State::fill_pair(GeometricPair* pair) {
  *pair = GeometricPair{};
  const int n = track();
  const RelativePose pose = expert.estimate(xy_ref, xy_cur, Prng::mix(kRansacSeed, pair_index++), inliers);
  nn::GeometricConfidence c;
  if (n > 0) {
    std::nth_element(flow_px.begin(), flow_px.begin() + n / 2, flow_px.end());
    c.parallax_px = flow_px[static_cast<std::size_t>(n / 2)];
  }
  pair->answered = pose.answered();
  if (pair->answered) {
    c.inlier_count = pose.inliers;
    c.inlier_ratio = pose.inlier_ratio();
    c.essential = pose.model == RelativePoseModel::kEssential;
    // The expert's X_cur = R X_ref + t inverted: p_older = R^T p_newer - R^T t.
    const Mat3 R = pose.R_cur_ref.transpose();
    const Vec3 t = -(R * pose.t_cur_ref);
    for (int r = 0; r < 3; ++r) {
      for (int k = 0; k < 3; ++k)
        pair->R_older_newer[static_cast<std::size_t>(3 * r + k)] = static_cast<float>(R(r, k));
      pair->t_older_newer_unit[static_cast<std::size_t>(r)] = static_cast<float>(t(r));
    }
    pair->has_translation = pose.status == ExpertStatus::kPose;
  }
  pair->gate_features = nn::encode_geometric(c);
}

bool PairGeometry::add_frame(const ImageView& image, GeometricPair* pair) {
  State& s = *state_;
  s.current ^= 1;
  s.pyramids[static_cast<std::size_t>(s.current)].build(image);
  const bool had = s.have_previous;
  s.have_previous = true;
  if (!had) return false;
  s.fill_pair(pair);
  return true;
}

}  // namespace uno::train
