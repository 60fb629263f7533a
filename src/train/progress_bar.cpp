#include "train/progress_bar.hpp"

#include <unistd.h>

#include <cmath>

namespace uno::train {
namespace {

constexpr int kBarWidth = 30;

}  // namespace

std::string format_duration(double seconds) {
  const auto s = static_cast<std::int64_t>(std::lround(std::max(seconds, 0.0)));
  char buffer[32];
  if (s >= 3600) {
    std::snprintf(buffer, sizeof(buffer), "%lldh%02lldm", static_cast<long long>(s / 3600),
                  static_cast<long long>(s / 60 % 60));
  } else if (s >= 60) {
    std::snprintf(buffer, sizeof(buffer), "%lldm%02llds", static_cast<long long>(s / 60),
                  static_cast<long long>(s % 60));
  } else {
    std::snprintf(buffer, sizeof(buffer), "%llds", static_cast<long long>(s));
  }
  return buffer;
}

ProgressBar::ProgressBar(std::int64_t total_steps, std::int64_t plain_every, std::FILE* out)
    : total_(total_steps), plain_every_(plain_every), out_(out), terminal_(isatty(fileno(out)) != 0) {}

void ProgressBar::update(std::int64_t step, double loss, double seconds_per_step) {
  const double eta = static_cast<double>(total_ - step) * seconds_per_step;
  if (!terminal_) {
    if (step % plain_every_ == 0 || step == total_) {
      std::fprintf(out_, "step %lld/%lld loss %.5f %.3f s/step ETA %s\n", static_cast<long long>(step),
                   static_cast<long long>(total_), loss, seconds_per_step, format_duration(eta).c_str());
      std::fflush(out_);
    }
    return;
  }
  const int filled = total_ > 0 ? static_cast<int>(kBarWidth * step / total_) : kBarWidth;
  const std::string bar = std::string(static_cast<std::size_t>(filled), '#') +
                          std::string(static_cast<std::size_t>(kBarWidth - filled), '.');
  std::fprintf(out_, "\r[%s] %lld/%lld loss %.5f %.3f s/step ETA %s   ", bar.c_str(), static_cast<long long>(step),
               static_cast<long long>(total_), loss, seconds_per_step, format_duration(eta).c_str());
  std::fflush(out_);
  drawn_ = true;
}

void ProgressBar::finish() {
  if (drawn_) std::fprintf(out_, "\n");
  drawn_ = false;
}

}  // namespace uno::train
