// PredictedRanges: which frames got only a motion-model pose, as ranges
// of frame indices for the run's summary. The first kMaxRanges ranges are
// kept (fixed storage, nothing allocates per frame); later ones are counted.
#pragma once

#include <array>
#include <cstdint>
#include <string>

namespace uno {

class PredictedRanges {
 public:
  static constexpr int kMaxRanges = 8;

  void add(std::uint64_t index) {
    if (count_ > 0 && ranges_[count_ - 1].last + 1 == index) {
      ranges_[count_ - 1].last = index;
    } else if (count_ < kMaxRanges) {
      ranges_[count_++] = Range{index, index};
    } else if (index != last_ + 1) {
      ++more_;
    }
    last_ = index;
  }
  // "3-5, 9" (" and N more" past kMaxRanges); empty without any.
  std::string describe() const {
    std::string text;
    for (int i = 0; i < count_; ++i) {
      if (i > 0) text.append(", ");
      text.append(std::to_string(ranges_[i].first));
      if (ranges_[i].last != ranges_[i].first) text.append("-").append(std::to_string(ranges_[i].last));
    }
    if (more_ > 0) text.append(" and ").append(std::to_string(more_)).append(" more");
    return text;
  }

 private:
  struct Range {
    std::uint64_t first = 0;
    std::uint64_t last = 0;
  };
  std::array<Range, kMaxRanges> ranges_{};
  int count_ = 0;
  int more_ = 0;
  std::uint64_t last_ = 0;
};

}  // namespace uno
