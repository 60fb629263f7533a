// NoDepthPrior: the "none" prior. It never answers, so the back-end runs
// on triangulation alone; Odometry::create with a nullptr prior behaves
// identically. Useful where an object is wanted (e.g. a CLI choosing its
// prior at run time).
#pragma once

#include "uno/depth_prior.hpp"

namespace uno {

class NoDepthPrior final : public DepthPrior {
 public:
  Status load(const Frame&) override { return ok_status(); }
  std::optional<float> depth_at(float, float) const override { return std::nullopt; }
  std::string describe() const override { return "none (pure triangulation)"; }
};

}  // namespace uno
