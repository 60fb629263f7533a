// Test doubles for the pipeline: a source of frames whose pixels encode
// their index, a processor that checks them and emits one estimate per
// frame (holding some back, as the two-view initialisation does), and a
// sink that records what reaches it. None allocates per frame.
#pragma once

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "pipeline/frame_processor.hpp"
#include "uno/camera/camera.hpp"
#include "uno/frame_source.hpp"
#include "uno/image.hpp"

namespace uno::test {

std::uint8_t pattern_pixel(std::uint64_t index, int x, int y);

struct PatternSourceOptions {
  SourceMode mode = SourceMode::kReplay;
  std::uint64_t frames = 20;
  std::optional<std::uint64_t> fail_at;  // next() fails at this frame
  int width = 64;
  int height = 48;
};

class PatternSource final : public FrameSource {
 public:
  explicit PatternSource(const PatternSourceOptions& options);
  SourceMode mode() const override { return options_.mode; }
  const Camera& camera() const override { return camera_; }
  std::string describe() const override { return "pattern source"; }
  std::optional<std::uint64_t> frame_count() const override;
  Result<std::optional<Frame>> next() override;

  // Called once, from the capture stage, when the stream ends.
  std::function<void()> on_end;

 private:
  PatternSourceOptions options_;
  Camera camera_;
  Image image_;
  std::uint64_t next_index_ = 0;
};

struct CheckingProcessorOptions {
  std::uint64_t held_frames = 3;          // estimates held back until this many frames arrived
  std::optional<std::uint64_t> fail_at;   // process() fails at this frame index
  std::atomic<bool>* gate = nullptr;      // process() waits until it is true
  int sleep_us = 0;                       // a slow VO stage
  std::size_t capacity = 1024;            // frames it can record
};

class CheckingProcessor final : public pipeline::FrameProcessor {
 public:
  explicit CheckingProcessor(const CheckingProcessorOptions& options);
  Status process(const Frame& frame, PoseSink& sink) override;
  Status finish(PoseSink& sink) override;

  const std::vector<std::uint64_t>& processed() const { return processed_; }
  std::uint64_t pattern_mismatches() const { return pattern_mismatches_; }
  std::uint64_t order_violations() const { return order_violations_; }

 private:
  Status emit_pending(PoseSink& sink);

  CheckingProcessorOptions options_;
  std::vector<std::uint64_t> processed_;
  std::vector<PoseEstimate> pending_;
  std::uint64_t pattern_mismatches_ = 0;
  std::uint64_t order_violations_ = 0;
};

class RecordingSink final : public PoseSink {
 public:
  explicit RecordingSink(std::size_t capacity, std::optional<std::size_t> fail_at_write = std::nullopt);
  Status write(const PoseEstimate& estimate) override;
  Status flush() override;

  const std::vector<std::uint64_t>& indices() const { return indices_; }
  int flushes() const { return flushes_; }

 private:
  std::vector<std::uint64_t> indices_;
  std::optional<std::size_t> fail_at_write_;
  int flushes_ = 0;
};

}  // namespace uno::test
