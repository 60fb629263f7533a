// A FrameSource that loses the picture for a while: it passes another
// source's frames through, but shows a flat grey image (a lens cap, a
// blinding light) for frames [first, first + count), and from then on it
// may pass only every `stride_after`-th frame of the inner source, so the
// camera comes back moving faster than it was lost. Frame indices stay
// contiguous; inner_index() says which inner frame each one was.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "uno/frame_source.hpp"

namespace uno::test {

class BlackoutSource final : public FrameSource {
 public:
  BlackoutSource(FrameSource& inner, std::uint64_t first, std::uint64_t count, int stride_after = 1)
      : inner_(inner), first_(first), count_(count), stride_after_(stride_after) {}

  SourceMode mode() const override { return inner_.mode(); }
  const Camera& camera() const override { return inner_.camera(); }
  std::string describe() const override { return "blackout over " + inner_.describe(); }
  std::optional<std::uint64_t> frame_count() const override { return std::nullopt; }

  Result<std::optional<Frame>> next() override {
    const std::uint64_t index = inner_index_.size();
    const int skip = index >= first_ + count_ ? stride_after_ - 1 : 0;
    for (int k = 0; k < skip; ++k) {
      auto skipped = inner_.next();
      if (!skipped || !skipped->has_value()) return skipped;
    }
    auto frame = inner_.next();
    if (!frame || !frame->has_value()) return frame;
    Frame& f = **frame;
    inner_index_.push_back(f.index);
    f.index = index;
    if (index >= first_ && index < first_ + count_) {
      constexpr std::uint8_t kGrey = 128;
      grey_.assign(static_cast<std::size_t>(f.image.width) * static_cast<std::size_t>(f.image.height), kGrey);
      f.image = ImageView{grey_.data(), f.image.width, f.image.height, f.image.width};
    }
    return frame;
  }

  const std::vector<std::uint64_t>& inner_index() const { return inner_index_; }

 private:
  FrameSource& inner_;
  std::uint64_t first_;
  std::uint64_t count_;
  int stride_after_;
  std::vector<std::uint64_t> inner_index_;
  std::vector<std::uint8_t> grey_;
};

}  // namespace uno::test
