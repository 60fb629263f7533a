#include "process_sampler.hpp"

#include <unistd.h>

#include <cstdio>
#include <cstring>

#include <dirent.h>

namespace uno::soak {
namespace {

// "VmRSS:" and "Threads:" lines of /proc/self/status.
void read_status(ProcessSample& s) {
  std::FILE* f = std::fopen("/proc/self/status", "r");
  if (f == nullptr) return;
  char line[256];
  while (std::fgets(line, sizeof line, f) != nullptr) {
    unsigned long long value = 0;
    if (std::sscanf(line, "VmRSS: %llu kB", &value) == 1) s.rss_kib = value;
    if (std::sscanf(line, "Threads: %llu", &value) == 1) s.threads = static_cast<int>(value);
  }
  std::fclose(f);
}

// Entries of /proc/self/fd, less the one opendir itself holds.
int count_open_fds() {
  DIR* dir = opendir("/proc/self/fd");
  if (dir == nullptr) return -1;
  int n = 0;
  while (const dirent* e = readdir(dir)) {
    if (std::strcmp(e->d_name, ".") != 0 && std::strcmp(e->d_name, "..") != 0) ++n;
  }
  closedir(dir);
  return n - 1;
}

}  // namespace

ProcessSample sample_process() {
  ProcessSample s;
  read_status(s);
  s.open_fds = count_open_fds();
  return s;
}

}  // namespace uno::soak
