#include "moe/moe_expert.hpp"

#include <algorithm>

#include "core/det_math.hpp"
#include "core/median.hpp"
#include "geometry/essential.hpp"
#include "geometry/triangulation.hpp"
#include "nn/networks/pose_expert.hpp"

namespace uno::moe {
namespace {

constexpr double kRadToDeg = 57.29577951308232;

Vec3 to_vec(const std::array<double, 3>& a) { return Vec3(a[0], a[1], a[2]); }

// det_math throughout: the gate's inputs and the answers are the same bits on every architecture.
double direction_angle_deg(const Vec3& a, const Vec3& b) {
  if (a.squaredNorm() == 0.0 || b.squaredNorm() == 0.0) return 0.0;
  return det_atan2(a.cross(b).norm(), a.dot(b)) * kRadToDeg;
}

}  // namespace

void learned_to_cur_ref(const nn::LearnedPose& pose, Mat3& R_cur_ref, Vec3& t_cur_ref_unit) {
  const Mat3 R_ref_cur = so3_exp(to_vec(pose.rotation_rad));
  R_cur_ref = R_ref_cur.transpose();
  t_cur_ref_unit = -(R_cur_ref * to_vec(pose.translation_unit));
}

Status MoeExpert::configure_model(const nn::ModelBundle& model, const nn::TensorDesc& features,
                                  const MoeOptions& options) {
  const int n = model.learned_experts();
  const int learned_experts = options.learned_experts;
  if (learned_experts > n) {
    return usage_error("learned_experts = " + std::to_string(learned_experts) + " but the model has " +
                       std::to_string(n));
  }
  learned_used_ = learned_experts > 0 ? learned_experts : n;
  if (learned_used_ == 0) return usage_error("the model has no learned experts");
  const auto pair = static_cast<std::int32_t>(nn::BundleSlot::kPair);
  const auto gate = static_cast<std::int32_t>(nn::BundleSlot::kGate);
  if (!model.has(pair) || !model.has(gate)) return usage_error("the model lacks the pair or the gate network");
  std::array<nn::NetworkValues, nn::networks::kMaxLearnedExperts> values;
  std::array<const nn::NetworkValues*, nn::networks::kMaxLearnedExperts> pointers{};
  for (int k = 1; k <= learned_used_; ++k) {
    if (!model.has(nn::expert_slot(k))) {
      return usage_error(std::string("the model lacks ") + nn::networks::expert_name(k));
    }
    values[static_cast<std::size_t>(k - 1)] = model.values(nn::expert_slot(k));
    pointers[static_cast<std::size_t>(k - 1)] = &values[static_cast<std::size_t>(k - 1)];
  }
  nn::Status s = experts_.configure(model.values(pair),
                                    std::span(pointers.data(), static_cast<std::size_t>(learned_used_)), features);
  if (s.ok()) s = gate_.configure(model.values(gate), n, experts_.volume_desc());
  if (!s.ok()) return usage_error(std::string("model experts or gate: ") + s.what);
  options_ = options;
  return ok_status();
}

Status MoeExpert::configure(const ExpertConfig& config) {
  config_ = config;
  scratch_.assign(static_cast<std::size_t>(std::max(config.max_points, 1)), 0.0);
  geometric_mask_.assign(static_cast<std::size_t>(std::max(config.max_points, 1)), 0);
  return geometric_.configure(config);
}

int MoeExpert::choose(const PairEncodings& pair, const PoseHypothesis& geometric) {
  if (!experts_.correlate(pair.ref->features, pair.cur->features).ok()) return -1;
  nn::GeometricConfidence c;
  c.inlier_count = geometric.inliers;
  c.inlier_ratio = geometric.inlier_ratio();
  c.parallax_px = det_tan(geometric.median_parallax_deg / kRadToDeg) * options_.focal_px;
  c.essential = geometric.model == RelativePoseModel::kEssential;
  if (gate_.choose(experts_.volume(), pair.cur->state, c) < 0) return -1;
  // The hard argmax over the experts this run may use: 0 .. N (`learned`: 1 .. N).
  // Forcing a learned choice where geometry has no answer was measured to
  // hurt (initialisations from learned poses; 2026-12-24-moe-output-convention.md).
  const auto logits = gate_.logits();
  const int first = options_.mode == ExpertMode::kLearned ? 1 : 0;
  int best = first;
  for (int k = first + 1; k <= learned_used_; ++k) {
    if (logits[static_cast<std::size_t>(k)] > logits[static_cast<std::size_t>(best)]) best = k;
  }
  return best;
}

PoseHypothesis MoeExpert::learned_hypothesis(const ExpertInput& edge, std::span<std::uint8_t> inlier_mask) {
  PoseHypothesis h;
  h.model = RelativePoseModel::kEssential;
  h.R_cur_ref = decision_.R_cur_ref;
  h.t_cur_ref = decision_.t_cur_ref_unit;
  h.scale = det_exp(decision_.learned.log_scale);
  h.points = static_cast<int>(edge.xy_ref.size());
  h.reason = "learned expert";
  const bool translation = h.t_cur_ref.squaredNorm() > 0.0;
  const Mat3 E = essential_from_pose(h.R_cur_ref, h.t_cur_ref);
  const double threshold_sq = config_.inlier_threshold_norm * config_.inlier_threshold_norm;
  std::fill(inlier_mask.begin(), inlier_mask.end(), std::uint8_t{0});
  int count = 0;
  for (std::size_t i = 0; i < edge.xy_ref.size(); ++i) {
    const Vec3 x_ref = edge.xy_ref[i].homogeneous();
    const Vec3 x_cur = edge.xy_cur[i].homogeneous();
    const Vec3 rotated = h.R_cur_ref * x_ref;
    const double err_sq = translation ? essential_sampson_sq(E, x_ref, x_cur)
                                      : (rotated.hnormalized() - edge.xy_cur[i]).squaredNorm();
    if (!(err_sq <= threshold_sq)) continue;
    inlier_mask[i] = 1;
    scratch_[static_cast<std::size_t>(count++)] = ray_angle_rad(h.R_cur_ref, x_ref, x_cur);
  }
  h.inliers = count;
  if (count > 0) {
    const std::span<double> angles(scratch_.data(), static_cast<std::size_t>(count));
    h.median_parallax_deg = upper_median_in_place(angles) * kRadToDeg;
  }
  h.confidence = h.inlier_ratio();
  if (count < config_.min_inliers) {
    h.status = ExpertStatus::kTooFewInliers;
  } else {
    h.status = translation ? ExpertStatus::kPose : ExpertStatus::kRotationOnly;
  }
  return h;
}

void MoeExpert::compare_all() {
  decision_.rotation_diff_deg.fill(0.0);
  decision_.direction_diff_deg.fill(0.0);
  for (int k = 1; k <= learned_used_; ++k) {
    nn::LearnedPose p;
    if (!experts_.run(k, p).ok()) continue;
    Mat3 R;
    Vec3 t;
    learned_to_cur_ref(p, R, t);
    decision_.rotation_diff_deg[static_cast<std::size_t>(k)] = rotation_angle_rad(R * decision_.R_cur_ref.transpose()) *
                                                               kRadToDeg;
    decision_.direction_diff_deg[static_cast<std::size_t>(k)] = direction_angle_deg(t, decision_.t_cur_ref_unit);
  }
}

PoseHypothesis MoeExpert::propose(const ExpertInput& edge, std::span<std::uint8_t> inlier_mask) {
  PoseHypothesis geometric = geometric_.propose(edge, inlier_mask);
  decision_ = MoeDecision{};
  decision_.R_cur_ref = geometric.R_cur_ref;
  decision_.t_cur_ref_unit = geometric.t_cur_ref;
  const auto* pair = static_cast<const PairEncodings*>(edge.features);
  if (pair == nullptr || pair->ref == nullptr || pair->cur == nullptr || !pair->ref->valid || !pair->cur->valid) {
    return geometric;
  }
  const int chosen = choose(*pair, geometric);
  if (chosen < 0) return geometric;
  decision_.gated = true;
  decision_.chosen = chosen;
  if (chosen > 0 && experts_.run(chosen, decision_.learned).ok()) {
    learned_to_cur_ref(decision_.learned, decision_.R_cur_ref, decision_.t_cur_ref_unit);
  }
  if (options_.mode == ExpertMode::kAll) compare_all();
  if (chosen == 0) return geometric;
  // The learned answer replaces the geometric one only where it explains the tracks.
  std::copy(inlier_mask.begin(), inlier_mask.end(), geometric_mask_.begin());
  const PoseHypothesis learned = learned_hypothesis(edge, inlier_mask);
  // By chance a wrong pose's epipolar lines pass near a few tens of points;
  // a right one explains about as many as the geometry.
  const bool vetoed = geometric.answered() && learned.inliers < options_.learned_inlier_share * geometric.inliers;
  if (learned.answered() && !vetoed) return learned;
  decision_.fallback = true;
  std::copy(geometric_mask_.begin(), geometric_mask_.begin() + static_cast<std::ptrdiff_t>(inlier_mask.size()),
            inlier_mask.begin());
  return geometric;
}

}  // namespace uno::moe
