#include "eval/focal_consistency.hpp"

#include <algorithm>
#include <cmath>

#include "pose/triangulation.hpp"

namespace uno {
namespace {

double scan_scale(int step) { return 1.0 + kFocalScanStep * (step - kFocalScanCentre); }

// Vertex of the parabola through (x - h, y0), (x, y1), (x + h, y2).
double parabola_vertex(double x, double h, double y0, double y1, double y2) {
  const double curvature = y0 - 2.0 * y1 + y2;
  if (!(curvature > 0.0)) return x;
  return x + 0.5 * h * (y0 - y2) / curvature;
}

}  // namespace

Status FocalConsistency::configure(const FocalScanOptions& options) {
  if (options.views < 1 || options.max_tracks < 1 || !(options.inlier_px > 0.0))
    return usage_error("focal consistency: views and max_tracks must be >= 1 and inlier_px > 0");
  options_ = options;
  const int w = camera_.width();
  const int h = camera_.height();
  for (auto& pyramid : pyramids_) UNO_TRY(pyramid.configure(w, h, options.pyramid_levels));
  UNO_TRY(detector_.configure(w, h, options.grid_cell_px, kCornerBorderPx));
  UNO_TRY(klt_.configure(options.max_tracks, KltParams{}));
  corners_.resize(static_cast<std::size_t>(detector_.cells_x() * detector_.cells_y()));  // one corner per cell at most
  return ok_status();
}

Status FocalConsistency::add_frame(const ImageView& image, const SE3& T_world_cam) {
  if (image.width != camera_.width() || image.height != camera_.height())
    return input_error("focal consistency: the image size differs from the calibration's");
  current_ ^= 1;
  pyramids_[static_cast<std::size_t>(current_)].build(image);
  if (batch_.T_cam_world.empty()) {
    start_batch(image, T_world_cam);
    return ok_status();
  }
  track(image, T_world_cam);
  if (static_cast<int>(batch_.T_cam_world.size()) > options_.views || uv_.empty()) {
    if (batch_.T_cam_world.size() > 1) done_.push_back(std::move(batch_));
    batch_ = Batch{};
    start_batch(image, T_world_cam);
  }
  return ok_status();
}

void FocalConsistency::start_batch(const ImageView& image, const SE3& T_world_cam) {
  const int found = std::min(detector_.detect(pyramids_[static_cast<std::size_t>(current_)].level(0), {}, corners_),
                             options_.max_tracks);
  uv_.clear();
  patches_.clear();
  track_of_.clear();
  batch_.T_cam_world.push_back(T_world_cam.inverse());
  for (int k = 0; k < found; ++k) {
    Vec2 xy;
    if (!camera_.undistort(corners_[static_cast<std::size_t>(k)].uv_px.cast<double>(), &xy)) continue;
    PatchTemplate patch;
    refiner_.make_template(image, corners_[static_cast<std::size_t>(k)].uv_px, &patch);
    track_of_.push_back(static_cast<int>(batch_.xy.size()));
    batch_.xy.push_back({xy});
    uv_.push_back(corners_[static_cast<std::size_t>(k)].uv_px);
    patches_.push_back(patch);
  }
}

void FocalConsistency::track(const ImageView& image, const SE3& T_world_cam) {
  batch_.T_cam_world.push_back(T_world_cam.inverse());
  const std::size_t n = uv_.size();
  guess_uv_ = uv_;
  status_.resize(n);
  klt_.track(pyramids_[static_cast<std::size_t>(current_ ^ 1)], pyramids_[static_cast<std::size_t>(current_)], uv_,
             guess_uv_, status_);
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (status_[i] != TrackStatus::kTracked) continue;
    (void)refiner_.refine(image, &patches_[i], &guess_uv_[i]);  // a failed refinement keeps KLT's position
    Vec2 xy;
    if (!camera_.undistort(guess_uv_[i].cast<double>(), &xy)) continue;
    batch_.xy[static_cast<std::size_t>(track_of_[i])].push_back(xy);
    uv_[kept] = guess_uv_[i];
    patches_[kept] = patches_[i];
    track_of_[kept] = track_of_[i];
    ++kept;
  }
  uv_.resize(kept);
  patches_.resize(kept);
  track_of_.resize(kept);
}

// The views that saw track t, their observations divided by the focal scale.
bool FocalConsistency::track_views(const Batch& batch, int t, double scale, std::vector<SE3>* poses,
                                   std::vector<Vec2>* xy) const {
  poses->clear();
  xy->clear();
  const std::vector<Vec2>& seen = batch.xy[static_cast<std::size_t>(t)];
  for (std::size_t v = 0; v < seen.size(); ++v) {
    poses->push_back(batch.T_cam_world[v]);
    xy->push_back(seen[v] / scale);
  }
  return poses->size() >= 2;
}

double FocalConsistency::track_error(const Batch& batch, int t, double scale, double* worst_px, int* views) const {
  std::vector<SE3> poses;
  std::vector<Vec2> xy;
  if (!track_views(batch, t, scale, &poses, &xy)) return -1.0;
  Vec3 p_world;
  if (!triangulate_multi_view(poses, xy, &p_world)) return -1.0;
  const double px_per_norm = camera_.intrinsics().fx * scale;
  double sum = 0.0;
  *worst_px = 0.0;
  for (std::size_t v = 0; v < poses.size(); ++v) {
    const Vec3 p = poses[v] * p_world;
    const double e_px = (p.head<2>() / p.z() - xy[v]).norm() * px_per_norm;
    *worst_px = std::max(*worst_px, e_px);
    sum += e_px * e_px;
  }
  *views = static_cast<int>(poses.size());
  return sum;
}

FocalScan FocalConsistency::scan() const {
  FocalScan scan;
  std::array<double, kFocalScanSteps> sum{};
  for (const Batch& batch : done_) {
    ++scan.batches;
    for (int t = 0; t < static_cast<int>(batch.xy.size()); ++t) {
      double worst_px = 0.0;
      int views = 0;
      std::array<double, kFocalScanSteps> track_sum{};
      track_sum[kFocalScanCentre] = track_error(batch, t, 1.0, &worst_px, &views);
      if (!(track_sum[kFocalScanCentre] >= 0.0) || worst_px > options_.inlier_px) continue;
      bool all = true;
      for (int s = 0; s < kFocalScanSteps && all; ++s) {
        if (s == kFocalScanCentre) continue;
        int unused = 0;
        track_sum[static_cast<std::size_t>(s)] = track_error(batch, t, scan_scale(s), &worst_px, &unused);
        all = track_sum[static_cast<std::size_t>(s)] >= 0.0;
      }
      if (!all) continue;  // every scale sees the same observations
      for (int s = 0; s < kFocalScanSteps; ++s) sum[static_cast<std::size_t>(s)] += track_sum[static_cast<std::size_t>(s)];
      ++scan.tracks;
      scan.observations += views;
    }
  }
  int best = 0;
  for (int s = 0; s < kFocalScanSteps; ++s) {
    const std::size_t i = static_cast<std::size_t>(s);
    scan.scale[i] = scan_scale(s);
    scan.rms_px[i] = scan.observations > 0 ? std::sqrt(sum[i] / scan.observations) : 0.0;
    if (scan.rms_px[i] < scan.rms_px[static_cast<std::size_t>(best)]) best = s;
  }
  const std::size_t i = static_cast<std::size_t>(best);
  scan.best_scale = scan.scale[i];
  if (best == 0 || best + 1 == kFocalScanSteps || scan.observations == 0) return scan;
  scan.best_scale = parabola_vertex(scan.scale[i], kFocalScanStep, scan.rms_px[i - 1], scan.rms_px[i], scan.rms_px[i + 1]);
  const double rise = kFocalScanObservableRise * scan.rms_px[i];
  scan.observable = scan.rms_px.front() >= rise && scan.rms_px.back() >= rise;
  return scan;
}

}  // namespace uno
