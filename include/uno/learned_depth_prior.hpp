// LearnedDepthPrior: the model's int8 depth network behind the DepthPrior
// seam (`uno run --depth-prior learned --model FILE`). load() runs on the
// keyframes the odometry hands it: the grey frame is area-averaged to the
// depth input (about 160 x 120 px whatever the camera), the network runs,
// and each output code becomes a depth in the prior's own units through a
// table built at creation. depth_at() interpolates that map bilinearly.
//
// Ownership: borrows the Model (its weights), which must outlive the prior.
// create() allocates every buffer; load() and depth_at() allocate nothing,
// and integer inference plus a fixed table give the same bits on every
// platform and thread count.
#pragma once

#include <memory>
#include <optional>
#include <string>

#include "uno/depth_prior.hpp"
#include "uno/model.hpp"

namespace uno {

class LearnedDepthPrior final : public DepthPrior {
 public:
  // kUsage when the model has no "depth" network or the frame is too small
  // for it.
  static Result<std::unique_ptr<LearnedDepthPrior>> create(const Model& model, int frame_width, int frame_height);
  ~LearnedDepthPrior() override;
  LearnedDepthPrior(const LearnedDepthPrior&) = delete;
  LearnedDepthPrior& operator=(const LearnedDepthPrior&) = delete;

  Status load(const Frame& frame) override;
  std::optional<float> depth_at(float u_px, float v_px) const override;
  std::string describe() const override;

  struct Impl;

 private:
  explicit LearnedDepthPrior(std::unique_ptr<Impl> impl);
  std::unique_ptr<Impl> impl_;
};

}  // namespace uno
