// FrameProcessor: what the pipeline's VO stage runs. The CLI adapts
// uno::Odometry to it (front-end + back-end); tests plug in doubles that
// check what reaches them. Same contract as Odometry: frames in index
// order, estimates to the sink in index order, no exception.
#pragma once

#include "uno/frame.hpp"
#include "uno/pose_sink.hpp"
#include "uno/result.hpp"

namespace uno::pipeline {

class FrameProcessor {
 public:
  virtual ~FrameProcessor() = default;
  // The frame's image is valid only during the call.
  virtual Status process(const Frame& frame, PoseSink& sink) = 0;
  // End of stream: emit whatever is still pending.
  virtual Status finish(PoseSink& sink) = 0;
};

}  // namespace uno::pipeline
