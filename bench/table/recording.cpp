#include "recording.hpp"

#include <algorithm>
#include <memory>

#include "uno/tools/dataset.hpp"
#include "uno/tools/synthetic.hpp"

namespace uno::bench {
namespace {

Status record_frames(FrameSource& source, std::size_t max_frames, Recording* out) {
  out->camera = source.camera();
  if (const auto count = source.frame_count()) {
    const std::size_t expected = max_frames == 0 ? *count : std::min<std::size_t>(*count, max_frames);
    out->images.reserve(expected);
    out->t_ns.reserve(expected);
  }
  while (max_frames == 0 || out->frames() < max_frames) {
    auto next = source.next();
    if (!next.ok()) return next.error();
    if (!next->has_value()) break;
    const Frame& frame = **next;
    out->images.emplace_back().assign(frame.image);
    out->t_ns.push_back(frame.t_ns);
  }
  if (out->frames() == 0) return input_error(source.describe() + ": no frames");
  return ok_status();
}

Result<Recording> load_synthetic(MotionProfile profile, std::size_t max_frames) {
  SyntheticConfig config;
  config.profile = profile;
  auto sequence = SyntheticSequence::create(config);
  if (!sequence.ok()) return sequence.error();
  Recording recording;
  UNO_TRY(record_frames(**sequence, max_frames, &recording));
  recording.groundtruth = (*sequence)->groundtruth();
  return recording;
}

Result<Recording> load_dataset(const std::filesystem::path& dir, std::size_t max_frames) {
  auto dataset = open_dataset(dir.string());
  if (!dataset.ok()) return dataset.error();
  Recording recording;
  UNO_TRY(record_frames(*dataset->source, max_frames, &recording));
  recording.groundtruth = std::move(dataset->groundtruth);
  return recording;
}

}  // namespace

std::size_t Recording::pixel_bytes() const {
  std::size_t bytes = 0;
  for (const Image& image : images) bytes += static_cast<std::size_t>(image.width()) * image.height();
  return bytes;
}

double Recording::duration_s() const {
  if (frames() < 2) return 0.0;
  const double span_s = ns_to_seconds(t_ns.back() - t_ns.front());
  return span_s * static_cast<double>(frames()) / static_cast<double>(frames() - 1);
}

Result<Recording> load_recording(const SequenceSpec& spec, std::size_t max_frames) {
  if (spec.profile) return load_synthetic(*spec.profile, max_frames);
  return load_dataset(spec.dir, max_frames);
}

}  // namespace uno::bench
