// A FrameSource whose camera stops: it passes another source's frames
// through, but after inner frame `first` it shows that frame's picture
// again for `count` more frames (a drone hovering, a robot waiting at a
// door) before it goes on with inner frame first + 1. Frame indices and
// times stay contiguous: the held frames and everything after them are
// one frame period apart, the period being the inner source's last step.
// inner_index() says which inner frame each one shows. `first` must be at
// least 1: the period is measured on the step into it.
#pragma once

#include <algorithm>
#include <cstdint>
#include <string>
#include <vector>

#include "uno/frame_source.hpp"

namespace uno::test {

class HoldSource final : public FrameSource {
 public:
  HoldSource(FrameSource& inner, std::uint64_t first, std::uint64_t count) : inner_(inner), first_(first), count_(count) {}

  SourceMode mode() const override { return inner_.mode(); }
  const Camera& camera() const override { return inner_.camera(); }
  std::string describe() const override { return "hold over " + inner_.describe(); }
  std::optional<std::uint64_t> frame_count() const override { return std::nullopt; }

  Result<std::optional<Frame>> next() override {
    const std::uint64_t index = inner_index_.size();
    if (index > first_ && index <= first_ + count_) return held(index);
    auto frame = inner_.next();
    if (!frame || !frame->has_value()) return frame;
    Frame& f = **frame;
    inner_index_.push_back(f.index);
    if (f.index + 1 == first_) previous_t_ns_ = f.t_ns;
    if (f.index == first_) keep(f);
    f.index = index;
    if (index > first_) f.t_ns += static_cast<TimeNs>(count_) * period_ns_;
    return frame;
  }

  const std::vector<std::uint64_t>& inner_index() const { return inner_index_; }

 private:
  void keep(const Frame& f) {
    held_ = f;
    period_ns_ = f.t_ns - previous_t_ns_;
    pixels_.resize(static_cast<std::size_t>(f.image.width) * static_cast<std::size_t>(f.image.height));
    for (int y = 0; y < f.image.height; ++y) {
      std::copy_n(f.image.row(y), f.image.width, pixels_.begin() + static_cast<std::ptrdiff_t>(y) * f.image.width);
    }
    held_.image = ImageView{pixels_.data(), f.image.width, f.image.height, f.image.width};
  }

  Result<std::optional<Frame>> held(std::uint64_t index) {
    inner_index_.push_back(first_);
    Frame f = held_;
    f.index = index;
    f.t_ns = held_.t_ns + static_cast<TimeNs>(index - first_) * period_ns_;
    return std::optional<Frame>(f);
  }

  FrameSource& inner_;
  std::uint64_t first_;
  std::uint64_t count_;
  TimeNs previous_t_ns_ = 0;
  TimeNs period_ns_ = 0;
  Frame held_;
  std::vector<std::uint8_t> pixels_;
  std::vector<std::uint64_t> inner_index_;
};

}  // namespace uno::test
