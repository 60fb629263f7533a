#include "vo/tracker.hpp"

#include <algorithm>

namespace uno {

Status Tracker::configure(const OdometryConfig& config, const PnpParams& pnp, StageTimes* times) {
  times_ = times;
  const int w = camera_.width();
  const int h = camera_.height();
  const int n = config.max_features;
  affine_refinement_ = config.affine_refinement;
  for (auto& pyramid : pyramids_) UNO_TRY(pyramid.configure(w, h, config.pyramid_levels));
  UNO_TRY(detector_.configure(w, h, config.grid_cell_px, kCornerBorderPx));
  UNO_TRY(klt_.configure(n, KltParams{}));
  UNO_TRY(pnp_.configure(n, pnp));
  guess_uv_.resize(n);
  klt_status_.resize(n);
  keep_.resize(n);
  // A detector returns at most one corner per grid cell.
  corners_.resize(detector_.cells_x() * detector_.cells_y());
  existing_uv_.resize(n);
  compensated_.resize(w, h);
  gate_.reset();
  return ok_status();
}

void Tracker::next_frame(const ImageView& image, TrackSet& tracks, const SE3* T_cam_world_pred) {
  (void)build(image);
  track(tracks, T_cam_world_pred);
  commit();
}

FrameVerdict Tracker::build(const ImageView& image) {
  const ScopedStageTimer timer(times_, VoStage::kPyramid);
  spare().build(image);
  quality_ = measure_frame_quality(spare());
  verdict_ = gate_.judge_next(quality_);
  if (verdict_ == FrameVerdict::kExposureJump) compensate_exposure(image);
  return verdict_;
}

// One gain and bias for the whole frame, through a table: an exposure
// change is global, and the pyramid is rebuilt from the mapped frame.
void Tracker::compensate_exposure(const ImageView& image) {
  std::int32_t gain_q8 = 256, bias = 0;
  gate_.exposure_map(quality_, &gain_q8, &bias);
  std::uint8_t table[256];
  for (int v = 0; v < 256; ++v) table[v] = static_cast<std::uint8_t>(std::clamp((gain_q8 * v) / 256 + bias, 0, 255));
  for (int y = 0; y < image.height; ++y) {
    const std::uint8_t* in = image.row(y);
    std::uint8_t* out = compensated_.row(y);
    for (int x = 0; x < image.width; ++x) out[x] = table[in[x]];
  }
  spare().build(compensated_.view());
  ++exposure_compensations_;
}

void Tracker::commit() {
  if (verdict_ == FrameVerdict::kUsable) gate_.accept(quality_);
  current_pyramid_ ^= 1;
  have_previous_ = true;
}

void Tracker::track(TrackSet& tracks, const SE3* T_cam_world_pred, int skipped_frames) {
  if (!have_previous_ || tracks.size() == 0) return;
  guess_positions(tracks, T_cam_world_pred, skipped_frames);
  follow(tracks);
}

bool Tracker::track_searched(TrackSet& tracks, const SE3& T_cam_world_pred, int skipped_frames, int search_radius_px) {
  const int n = tracks.size();
  if (!have_previous_ || n == 0) return false;
  guess_positions(tracks, &T_cam_world_pred, skipped_frames);
  const ImagePyramid& prev = pyramids_[current_pyramid_];
  const int radius = search_radius_px >> (prev.levels() - 1);
  ShiftSearchResult shift;
  {
    const ScopedStageTimer timer(times_, VoStage::kKlt);
    shift = search_common_shift(prev, spare(), tracks.uv_px(), std::span<const Vec2f>(guess_uv_.data(), n), radius);
  }
  if (shift.found) {
    for (int i = 0; i < n; ++i) guess_uv_[i] += shift.shift_px;
  }
  follow(tracks);
  return shift.found;
}

void Tracker::follow(TrackSet& tracks) {
  const int n = tracks.size();
  const std::span<Vec2f> uv = tracks.uv_px();
  const ImagePyramid& prev = pyramids_[current_pyramid_];
  const ImagePyramid& cur = pyramids_[current_pyramid_ ^ 1];
  {
    const ScopedStageTimer timer(times_, VoStage::kKlt);
    klt_.track(prev, cur, uv, std::span<Vec2f>(guess_uv_.data(), n), std::span<TrackStatus>(klt_status_.data(), n));
  }
  if (affine_refinement_) {
    make_templates(tracks, n);
    refine_tracked(tracks, n);
  }

  const std::span<Vec2> xy = tracks.xy_norm();
  for (int i = 0; i < n; ++i) {
    keep_[i] = 0;
    if (klt_status_[i] != TrackStatus::kTracked) continue;
    Vec2 xy_new;
    if (!camera_.undistort(guess_uv_[i].cast<double>(), &xy_new)) continue;
    uv[i] = guess_uv_[i];
    xy[i] = xy_new;
    keep_[i] = 1;
  }
  tracks.compact(std::span<const std::uint8_t>(keep_.data(), n));
}

// Tracks with a landmark start where it projects at the prediction. After
// dropped frames the others start shifted by those starts' mean motion
// (the image motion of the whole gap), where the last position would be
// as many frames' motion away.
void Tracker::guess_positions(const TrackSet& tracks, const SE3* T_cam_world_pred, int skipped_frames) {
  const int n = tracks.size();
  const std::span<const Vec2f> uv = tracks.uv_px();
  Vec2f shift_sum(0.0f, 0.0f);
  int shifted = 0;
  for (int i = 0; i < n; ++i) {
    guess_uv_[i] = uv[i];
    if (T_cam_world_pred == nullptr || !tracks.has_point(i)) continue;
    Vec2 predicted;
    if (camera_.project(*T_cam_world_pred * tracks.p_world(i), &predicted) && camera_.in_image(predicted)) {
      guess_uv_[i] = predicted.cast<float>();
      shift_sum += guess_uv_[i] - uv[i];
      ++shifted;
    }
  }
  if (skipped_frames == 0 || shifted == 0) return;
  const Vec2f shift = shift_sum / static_cast<float>(shifted);
  for (int i = 0; i < n; ++i) {
    if (tracks.has_point(i)) continue;
    const Vec2f guess = uv[i] + shift;
    if (camera_.in_image(guess.cast<double>())) guess_uv_[i] = guess;
  }
}

// A refinement that fails leaves the KLT position (see the refiner).
void Tracker::refine_tracked(TrackSet& tracks, int n) {
  const ScopedStageTimer timer(times_, VoStage::kAffineRefinement);
  const ImageView image = pyramids_[current_pyramid_ ^ 1].level(0);
  for (int i = 0; i < n; ++i) {
    if (klt_status_[i] == TrackStatus::kTracked) (void)refiner_.refine(image, &tracks.patch(i), &guess_uv_[i]);
  }
}

// The templates of the tracks KLT has just followed out of their birth
// frame. That frame is still the kept one (tracks are born at the kept
// frame, and a frame is kept only once tracked), so the template is the one
// the birth would have made, and none is made for the tracks KLT loses at
// once. A track's template never changes after it is made.
// Timed only in the frames that make one (the stage's runs stay its frames).
void Tracker::make_templates(TrackSet& tracks, int n) {
  const auto wanted = [&](int i) { return klt_status_[i] == TrackStatus::kTracked && !tracks.patch(i).made; };
  int i = 0;
  while (i < n && !wanted(i)) ++i;
  if (i == n) return;
  const ScopedStageTimer timer(times_, VoStage::kTemplates);
  const ImageView birth = pyramids_[current_pyramid_].level(0);
  const std::span<const Vec2f> uv = tracks.uv_px();
  for (; i < n; ++i) {
    if (wanted(i)) refiner_.make_template(birth, uv[i], &tracks.patch(i));
  }
}

bool Tracker::detect(TrackSet& tracks, const TrackOrigin& origin) {
  const int free_slots = tracks.capacity() - tracks.size();
  if (free_slots <= 0) return false;
  const int n = tracks.size();
  const ImageView& image = pyramids_[current_pyramid_].level(0);
  std::copy(tracks.uv_px().begin(), tracks.uv_px().end(), existing_uv_.begin());
  int found = 0;
  {
    const ScopedStageTimer timer(times_, VoStage::kCorners);
    found = detector_.detect(image, std::span<const Vec2f>(existing_uv_.data(), n),
                             std::span<Corner>(corners_.data(), corners_.size()));
  }
  const int added = std::min(found, free_slots);
  for (int k = 0; k < added; ++k) {
    Vec2 xy;
    if (!camera_.undistort(corners_[k].uv_px.cast<double>(), &xy)) continue;
    TrackOrigin o = origin;
    o.xy_norm = xy;
    tracks.add(next_track_id_++, corners_[k].uv_px, xy, o);
  }
  return found > free_slots;
}

std::optional<SE3> Tracker::locate(TrackSet& tracks, const SE3& T_world_pred, std::uint64_t seed) {
  const ScopedStageTimer timer(times_, VoStage::kPnp);
  const int n = tracks.size();
  const int m = pnp_.gather(tracks, tracks.ids(), tracks.xy_norm());
  PnpResult r = pnp_.refine(m, T_world_pred.inverse());
  if (!r.ok || 2 * r.inliers < m) r = pnp_.solve(m, seed);
  if (!r.ok) return std::nullopt;
  for (int i = 0; i < n; ++i) keep_[i] = 1;
  for (int k = 0; k < m; ++k) {
    if (!pnp_.inlier(k)) keep_[pnp_.track_of(k)] = 0;
  }
  tracks.compact(std::span<const std::uint8_t>(keep_.data(), n));
  return r.T_cam_world.inverse();
}

}  // namespace uno
