#include "nn/networks/expert_runner.hpp"

#include <algorithm>
#include <cmath>

#include "nn/networks/pair_correlation.hpp"

namespace uno::nn {

LearnedPose decode_pose(std::span<const std::int8_t> out, const QuantParams& quant) {
  LearnedPose p;
  double norm2 = 0.0;
  for (std::size_t i = 0; i < 3; ++i) {
    p.rotation_rad[i] = networks::pose_rotation_rad(dequantize_value(out[networks::kPoseRotation + i], quant));
    p.translation_unit[i] = dequantize_value(out[networks::kPoseTranslation + i], quant);
    norm2 += p.translation_unit[i] * p.translation_unit[i];
  }
  // sqrt is correctly rounded (IEEE): the same bits everywhere.
  const double norm = std::sqrt(norm2);
  for (double& t : p.translation_unit) t = norm > 0.0 ? t / norm : 0.0;
  p.log_scale = networks::pose_log_scale(dequantize_value(out[networks::kPoseLogScale], quant));
  return p;
}

Status LearnedExpertRunner::configure(const NetworkValues& pair, std::span<const NetworkValues* const> experts,
                                      const TensorDesc& features) {
  expert_count_ = 0;
  if (experts.size() > experts_.size()) return fail(ErrorKind::kCapacity, "more than kMaxLearnedExperts experts");
  if (!(pair.inputs[0] == features.quant) || !(pair.inputs[1] == features.quant)) {
    return fail(ErrorKind::kBadQuant, "pair network inputs are not at the encoder features' quantisation");
  }
  const Shape f = features.shape;
  UNO_NN_TRY(pair_.configure(networks::pair_correlation_spec(f.h, f.w), pair));
  for (std::size_t k = 0; k < experts.size(); ++k) {
    if (!(experts[k]->inputs[0] == pair_.output_desc(0).quant)) {
      return fail(ErrorKind::kBadQuant, "expert input is not at the correlation volume's quantisation",
                  static_cast<std::int32_t>(k + 1));
    }
    const auto id = static_cast<std::int32_t>(k + 1);
    UNO_NN_TRY(experts_[k].configure(networks::pose_expert_spec(id, f.h, f.w), *experts[k]));
  }
  expert_count_ = static_cast<std::int32_t>(experts.size());
  return ok_status();
}

Status LearnedExpertRunner::correlate(std::span<const std::int8_t> features_i,
                                      std::span<const std::int8_t> features_j) {
  if (!pair_.configured()) return fail(ErrorKind::kNotConfigured, "LearnedExpertRunner before configure");
  if (features_i.size() != pair_.input(0).size() || features_j.size() != pair_.input(1).size()) {
    return fail(ErrorKind::kBadShape, "feature maps differ from the configured shape");
  }
  std::ranges::copy(features_i, pair_.input(0).begin());
  std::ranges::copy(features_j, pair_.input(1).begin());
  return pair_.invoke();
}

Status LearnedExpertRunner::run(std::int32_t k, LearnedPose& pose) {
  if (k < 1 || k > expert_count_) return fail(ErrorKind::kBadParams, "no learned expert of that index", k);
  NetworkRunner& e = experts_[static_cast<std::size_t>(k - 1)];
  std::ranges::copy(pair_.output(0), e.input(0).begin());
  UNO_NN_TRY(e.invoke());
  pose = decode_pose(e.output(0), e.output_desc(0).quant);
  return ok_status();
}

}  // namespace uno::nn
