#include "vo/initialiser.hpp"

#include "pose/triangulation.hpp"
#include "vo/vo_params.hpp"

namespace uno {
namespace {

constexpr double kInitMinPointParallaxDeg = 0.5;

}  // namespace

Status Initialiser::configure(PoseExpert& expert, const ExpertConfig& expert_config, const PnpParams& pnp) {
  expert_ = &expert;
  UNO_TRY(expert.configure(expert_config));
  const int n = expert_config.max_points;
  UNO_TRY(pnp_.configure(n, pnp));
  ref_xy_.resize(n);
  inlier_mask_.resize(n);
  keep_.resize(n);
  p_ref_unit_.resize(n);
  return ok_status();
}

void Initialiser::start_reference(std::uint64_t frame_index, const SE3& T_world_ref, int tracks) {
  ref_index_ = frame_index;
  T_world_ref_ = T_world_ref;
  ref_tracks_ = tracks;
}

bool Initialiser::reference_fading(int tracks) const {
  return tracks < vo_params::kInitMinTracks || tracks < vo_params::kInitMinSurvival * ref_tracks_;
}

bool Initialiser::propose(const TrackSet& tracks, std::uint64_t frame_index, std::uint64_t seed, const void* features) {
  const int n = tracks.size();
  for (int i = 0; i < n; ++i) ref_xy_[i] = tracks.origin(i).xy_norm;
  ExpertInput edge;
  edge.ref_frame_index = ref_index_;
  edge.cur_frame_index = frame_index;
  edge.xy_ref = reference_xy(n);
  edge.xy_cur = tracks.xy_norm();
  edge.seed = seed;
  edge.features = features;
  hypothesis_ = expert_->propose(edge, std::span<std::uint8_t>(inlier_mask_.data(), n));
  if (hypothesis_.answered()) last_R_ref_cam_ = hypothesis_.R_cur_ref.transpose();
  const double min_parallax_deg = n < vo_params::kInitFadingSurvival * ref_tracks_
                                      ? vo_params::kInitMinParallaxFadingDeg
                                      : vo_params::kInitMinParallaxDeg;
  return hypothesis_.status == ExpertStatus::kPose && hypothesis_.median_parallax_deg >= min_parallax_deg;
}

bool Initialiser::initialise_map(TrackSet& tracks, std::uint64_t frame_index, DepthPriorFitter& fitter,
                                 MotionModel& motion) {
  const SE3 T_cur_ref_unit(hypothesis_.R_cur_ref, hypothesis_.t_cur_ref);
  if (triangulate_inliers(tracks, T_cur_ref_unit) < vo_params::kInitMinPoints) return false;
  const double scale = map_scale(frame_index, tracks.size(), fitter, T_cur_ref_unit);
  place_map(tracks, scale);
  const SE3 T_cur_ref(hypothesis_.R_cur_ref, scale * hypothesis_.t_cur_ref);
  SE3 T_world_cur = T_world_ref_ * T_cur_ref.inverse();
  // Refine against the fresh map so the first tracked pose is a PnP pose
  // like every later one.
  const int m = pnp_.gather(tracks, tracks.ids(), tracks.xy_norm());
  const PnpResult refined = pnp_.refine(m, T_world_cur.inverse());
  if (refined.ok) T_world_cur = refined.T_cam_world.inverse();
  motion.reset(T_world_ref_, T_world_cur, frame_index);
  motion.drop_velocity();  // the pending frames, posed next, set it
  if (hypothesis_.model == RelativePoseModel::kHomography) ++homography_inits_;
  return true;
}

int Initialiser::triangulate_inliers(const TrackSet& tracks, const SE3& T_cur_ref_unit) {
  int good = 0;
  for (int i = 0; i < tracks.size(); ++i) {
    keep_[i] = 0;
    if (inlier_mask_[i] == 0) continue;
    const Triangulated tri = triangulate_two_view(T_cur_ref_unit, ref_xy_[i], tracks.xy_norm()[i]);
    if (!tri.valid || tri.parallax_deg < kInitMinPointParallaxDeg) continue;
    p_ref_unit_[i] = tri.p_ref;
    keep_[i] = 1;
    ++good;
  }
  return good;
}

double Initialiser::map_scale(std::uint64_t frame_index, int n, DepthPriorFitter& fitter, const SE3& T_cur_ref_unit) {
  const double frames = static_cast<double>(frame_index - ref_index_);
  const double step_m = recovery_velocity_m_.norm();
  const double scale = step_m > 0 ? step_m * frames : 1.0;
  const std::optional<double> prior_scale = fitter.carry_scale(std::span<const std::uint8_t>(keep_.data(), n),
                                                               std::span<const Vec3>(p_ref_unit_.data(), n),
                                                               T_cur_ref_unit);
  return prior_scale ? *prior_scale : scale;
}

void Initialiser::place_map(TrackSet& tracks, double scale) {
  for (int i = 0; i < tracks.size(); ++i) {
    tracks.clear_point(i);
    tracks.origin(i).T_world_cam = T_world_ref_;
    if (keep_[i] != 0) tracks.set_point(i, T_world_ref_ * (scale * p_ref_unit_[i]), hypothesis_.median_parallax_deg);
  }
}

void Initialiser::lose(const Vec3& step_m) {
  recovering_ = true;
  recovery_velocity_m_ = step_m;
}

SE3 Initialiser::pose_by_rotation(const Mat3& R_ref_cam, std::uint64_t frame_index) {
  ++rotation_only_frames_;
  const double frames = static_cast<double>(frame_index - ref_index_);
  const Vec3 t_world_m = T_world_ref_.translation() + (recovering_ ? frames : 0.0) * recovery_velocity_m_;
  return SE3(T_world_ref_.rotation() * R_ref_cam, t_world_m);
}

WindowKeyframe Initialiser::reference_keyframe() const {
  WindowKeyframe reference;
  reference.frame_index = ref_index_;
  reference.T_world_cam = T_world_ref_;
  return reference;
}

}  // namespace uno
