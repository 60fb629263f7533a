// A FrameSource that may end early: another source's first `frames`
// frames, unchanged, or all of them when `frames` is nullopt (the short
// runs of support/short_run.hpp over a dataset: max_test_frames()).
#pragma once

#include <algorithm>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>

#include "uno/frame_source.hpp"

namespace uno::test {

class PrefixSource final : public FrameSource {
 public:
  PrefixSource(FrameSource& inner, std::optional<int> frames)
      : inner_(inner), frames_(frames ? static_cast<std::uint64_t>(*frames) : kAll) {}

  SourceMode mode() const override { return inner_.mode(); }
  const Camera& camera() const override { return inner_.camera(); }
  std::string describe() const override {
    return frames_ == kAll ? inner_.describe() : "first " + std::to_string(frames_) + " of " + inner_.describe();
  }
  std::optional<std::uint64_t> frame_count() const override {
    const std::optional<std::uint64_t> inner = inner_.frame_count();
    return inner ? std::optional<std::uint64_t>(std::min(*inner, frames_)) : std::nullopt;
  }

  Result<std::optional<Frame>> next() override {
    if (delivered_ == frames_) return std::optional<Frame>{};
    auto frame = inner_.next();
    if (frame && frame->has_value()) ++delivered_;
    return frame;
  }

 private:
  static constexpr std::uint64_t kAll = std::numeric_limits<std::uint64_t>::max();
  FrameSource& inner_;
  std::uint64_t frames_;
  std::uint64_t delivered_ = 0;
};

}  // namespace uno::test
