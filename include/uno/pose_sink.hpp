// PoseSink: where estimates go (a trajectory file, a flight controller
// link, a test's recorder). Called in frame order, exactly once per frame,
// including frames without a pose (state kNoEstimate): a file sink skips
// those, a counting sink counts them.
#pragma once

#include "uno/pose_estimate.hpp"
#include "uno/result.hpp"

namespace uno {

class PoseSink {
 public:
  virtual ~PoseSink() = default;
  virtual Status write(const PoseEstimate& estimate) = 0;
  virtual Status flush() = 0;
};

}  // namespace uno
