// A DepthPrior made from a synthetic sequence's ground-truth depth under an
// affine map the odometry does not know, plus relative noise: what a good
// monocular depth network gives (affine-invariant depth), with known truth.
#pragma once

#include <cmath>
#include <vector>

#include "core/prng.hpp"
#include "uno/depth_prior.hpp"
#include "uno/tools/synthetic.hpp"

namespace uno::test {

struct AffineCorruption {
  double scale = 0.37;        // prior = scale * depth_m + shift
  double shift = 1.2;
  double noise_rel = 0.02;    // uniform relative noise of +- this on the depth
  std::uint64_t seed = 7;
};

class GtDepthPrior final : public DepthPrior {
 public:
  GtDepthPrior(SyntheticSequence& sequence, const AffineCorruption& corruption)
      : sequence_(sequence), corruption_(corruption) {
    const SyntheticConfig& config = sequence.config();
    width_ = config.width;
    height_ = config.height;
    prior_.resize(static_cast<std::size_t>(width_) * static_cast<std::size_t>(height_));
  }

  // The sequence has just rendered `frame` (next()), so its depth buffer is
  // this frame's.
  Status load(const Frame& frame) override {
    const std::span<const float> depth = sequence_.depth_m();
    if (depth.size() != prior_.size()) return runtime_error("ground-truth depth not rendered");
    Prng prng(Prng::mix(corruption_.seed, frame.index));
    for (std::size_t i = 0; i < depth.size(); ++i) {
      const double d = depth[i];
      const double noisy = d * (1.0 + corruption_.noise_rel * (2.0 * prng.uniform01() - 1.0));
      prior_[i] = d > 0.0 ? static_cast<float>(corruption_.scale * noisy + corruption_.shift) : 0.0f;
    }
    ++loads_;
    return ok_status();
  }

  std::optional<float> depth_at(float u_px, float v_px) const override {
    const int u = static_cast<int>(std::lround(u_px));
    const int v = static_cast<int>(std::lround(v_px));
    if (loads_ == 0 || u < 0 || v < 0 || u >= width_ || v >= height_) return std::nullopt;
    const float value = prior_[static_cast<std::size_t>(v) * static_cast<std::size_t>(width_) + static_cast<std::size_t>(u)];
    if (!(value > 0.0f)) return std::nullopt;
    return value;
  }

  std::string describe() const override { return "ground truth under an affine map"; }
  int loads() const { return loads_; }

 private:
  SyntheticSequence& sequence_;
  AffineCorruption corruption_;
  int width_ = 0;
  int height_ = 0;
  std::vector<float> prior_;
  int loads_ = 0;
};

}  // namespace uno::test
