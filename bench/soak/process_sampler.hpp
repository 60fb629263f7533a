// What a soak watches of its own process, read from /proc/self: resident
// memory, open file descriptors and threads. Linux only (the boards'
// system); each read is a few syscalls, taken every few hundred frames.
#pragma once

#include <cstdint>

namespace uno::soak {

struct ProcessSample {
  std::uint64_t rss_kib = 0;
  int open_fds = 0;
  int threads = 0;
};

ProcessSample sample_process();

}  // namespace uno::soak
