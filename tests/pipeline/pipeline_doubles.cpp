#include "pipeline_doubles.hpp"

#include <chrono>
#include <cstdlib>
#include <thread>

namespace uno::test {
namespace {

constexpr TimeNs kFramePeriodNs = 33'333'333;

Camera pattern_camera(int width, int height) {
  CameraIntrinsics k;
  k.fx = k.fy = 100.0;
  k.cx = (width - 1) / 2.0;
  k.cy = (height - 1) / 2.0;
  k.width = width;
  k.height = height;
  auto camera = Camera::create(k);
  if (!camera) std::abort();  // fixed, valid parameters: a test bug otherwise
  return *camera;
}

bool has_pattern(const Frame& frame) {
  for (int y = 0; y < frame.image.height; ++y) {
    for (int x = 0; x < frame.image.width; ++x) {
      if (frame.image.at(x, y) != pattern_pixel(frame.index, x, y)) return false;
    }
  }
  return true;
}

}  // namespace

std::uint8_t pattern_pixel(std::uint64_t index, int x, int y) {
  return static_cast<std::uint8_t>(index * 37 + static_cast<std::uint64_t>(x) + 3 * static_cast<std::uint64_t>(y));
}

PatternSource::PatternSource(const PatternSourceOptions& options)
    : options_(options), camera_(pattern_camera(options.width, options.height)), image_(options.width, options.height) {}

std::optional<std::uint64_t> PatternSource::frame_count() const {
  if (options_.mode == SourceMode::kLive) return std::nullopt;
  return options_.frames;
}

Result<std::optional<Frame>> PatternSource::next() {
  if (options_.fail_at && next_index_ == *options_.fail_at) {
    return input_error("pattern source: frame " + std::to_string(next_index_) + " unreadable");
  }
  if (next_index_ == options_.frames) {
    if (on_end) on_end();
    return std::optional<Frame>{};
  }
  for (int y = 0; y < image_.height(); ++y) {
    for (int x = 0; x < image_.width(); ++x) image_.at(x, y) = pattern_pixel(next_index_, x, y);
  }
  const std::uint64_t index = next_index_++;
  return std::optional<Frame>(Frame{index, static_cast<TimeNs>(index) * kFramePeriodNs, image_.view()});
}

CheckingProcessor::CheckingProcessor(const CheckingProcessorOptions& options) : options_(options) {
  processed_.reserve(options.capacity);
  pending_.reserve(options.capacity);
}

Status CheckingProcessor::process(const Frame& frame, PoseSink& sink) {
  if (options_.gate != nullptr) options_.gate->wait(false, std::memory_order_acquire);
  if (options_.sleep_us > 0) std::this_thread::sleep_for(std::chrono::microseconds(options_.sleep_us));
  if (options_.fail_at && frame.index == *options_.fail_at) return runtime_error("checking processor: failed at frame " + std::to_string(frame.index));
  if (!has_pattern(frame)) ++pattern_mismatches_;
  if (!processed_.empty() && frame.index <= processed_.back()) ++order_violations_;
  processed_.push_back(frame.index);
  PoseEstimate estimate;
  estimate.index = frame.index;
  estimate.t_ns = frame.t_ns;
  estimate.state = TrackingState::kTracking;
  pending_.push_back(estimate);
  if (processed_.size() < options_.held_frames) return ok_status();
  return emit_pending(sink);
}

Status CheckingProcessor::finish(PoseSink& sink) { return emit_pending(sink); }

Status CheckingProcessor::emit_pending(PoseSink& sink) {
  for (const PoseEstimate& estimate : pending_) UNO_TRY(sink.write(estimate));
  pending_.clear();
  return ok_status();
}

RecordingSink::RecordingSink(std::size_t capacity, std::optional<std::size_t> fail_at_write)
    : fail_at_write_(fail_at_write) {
  indices_.reserve(capacity);
}

Status RecordingSink::write(const PoseEstimate& estimate) {
  if (fail_at_write_ && indices_.size() == *fail_at_write_) return runtime_error("recording sink: disk full");
  indices_.push_back(estimate.index);
  return ok_status();
}

Status RecordingSink::flush() {
  ++flushes_;
  return ok_status();
}

}  // namespace uno::test
