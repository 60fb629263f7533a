// The producer side of a v4l2loopback device, for the VM tests: sets the
// output format, then write()s the same frame every kFramePeriodMs from a
// thread until destroyed (v4l2loopback 0.12.7 takes frames by write(), not
// by mmap streaming on its output side).
#pragma once

#include <atomic>
#include <cstdint>
#include <string>
#include <thread>
#include <vector>

namespace uno::test {

// The first node whose driver is v4l2loopback, or "".
std::string find_loopback();

class LoopbackProducer {
 public:
  static constexpr int kFramePeriodMs = 50;
  // Frames written but not yet read that a consumer may still get after pause().
  static constexpr int kMaxBuffered = 8;
  ~LoopbackProducer();
  // "" on success, else what failed.
  std::string start(const std::string& device, std::uint32_t fourcc, int width, int height, std::vector<std::uint8_t> frame);
  // No more frames (the device stays open): the consumer's next poll times out.
  void pause();

 private:
  int fd_ = -1;
  std::vector<std::uint8_t> frame_;
  std::atomic<bool> stop_{false};
  std::thread writer_;
};

}  // namespace uno::test
