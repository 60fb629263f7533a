// ProgressBar: the training loop's progress on stderr. On a terminal one
// line redrawn in place (bar, step, loss, time per step, ETA); otherwise a
// plain line every `plain_every` steps, so logs stay readable.
#pragma once

#include <cstdint>
#include <cstdio>
#include <string>

namespace uno::train {

class ProgressBar {
 public:
  ProgressBar(std::int64_t total_steps, std::int64_t plain_every, std::FILE* out);

  void update(std::int64_t step, double loss, double seconds_per_step);
  // Ends the redrawn line (before any other message).
  void finish();

 private:
  std::int64_t total_;
  std::int64_t plain_every_;
  std::FILE* out_;
  bool terminal_;
  bool drawn_ = false;
};

// "1h02m", "4m05s", "12s".
std::string format_duration(double seconds);

}  // namespace uno::train
