#include "forked_run.hpp"

#include <sys/resource.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <string>

namespace uno::bench {
namespace {

constexpr double kKibPerMib = 1024.0;

void set_error(RunMetrics* m, const std::string& message) {
  m->ok = false;
  std::snprintf(m->error, sizeof m->error, "%s", message.c_str());
}

bool write_all(int fd, const void* data, std::size_t size) {
  const auto* p = static_cast<const char*>(data);
  while (size > 0) {
    const ssize_t n = ::write(fd, p, size);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return false;
    p += n;
    size -= static_cast<std::size_t>(n);
  }
  return true;
}

std::size_t read_all(int fd, void* data, std::size_t size) {
  auto* p = static_cast<char*>(data);
  std::size_t got = 0;
  while (got < size) {
    const ssize_t n = ::read(fd, p + got, size - got);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) break;
    got += static_cast<std::size_t>(n);
  }
  return got;
}

std::string describe_exit(int status) {
  if (WIFSIGNALED(status)) return "child killed by signal " + std::to_string(WTERMSIG(status));
  return "child exited with status " + std::to_string(WEXITSTATUS(status)) + " without a result";
}

[[noreturn]] void child_main(int fd, const std::function<RunMetrics()>& body) {
  const RunMetrics metrics = body();
  const bool written = write_all(fd, &metrics, sizeof metrics);
  std::fflush(stderr);
  ::_exit(written ? 0 : 1);  // no atexit handlers, no parent state torn down twice
}

}  // namespace

double current_rss_mb() {
  long pages_total = 0, pages_resident = 0;
  std::FILE* f = std::fopen("/proc/self/statm", "r");
  if (f == nullptr) return 0.0;
  const int fields = std::fscanf(f, "%ld %ld", &pages_total, &pages_resident);
  std::fclose(f);
  if (fields != 2) return 0.0;
  return static_cast<double>(pages_resident) * static_cast<double>(::sysconf(_SC_PAGESIZE)) / (kKibPerMib * kKibPerMib);
}

bool reset_peak_rss() {
  std::FILE* f = std::fopen("/proc/self/clear_refs", "w");
  if (f == nullptr) return false;
  const bool written = std::fputs("5", f) >= 0;
  return std::fclose(f) == 0 && written;
}

RunMetrics run_forked(const std::function<RunMetrics()>& body) {
  RunMetrics metrics;
  int fds[2];
  if (::pipe(fds) != 0) {
    set_error(&metrics, std::string("pipe: ") + std::strerror(errno));
    return metrics;
  }
  std::fflush(nullptr);  // the child must not re-emit buffered output
  const pid_t pid = ::fork();
  if (pid < 0) {
    ::close(fds[0]);
    ::close(fds[1]);
    set_error(&metrics, std::string("fork: ") + std::strerror(errno));
    return metrics;
  }
  if (pid == 0) {
    ::close(fds[0]);
    child_main(fds[1], body);
  }
  ::close(fds[1]);
  const std::size_t got = read_all(fds[0], &metrics, sizeof metrics);
  ::close(fds[0]);
  int status = 0;
  rusage usage{};
  while (::wait4(pid, &status, 0, &usage) < 0 && errno == EINTR) {
  }
  if (got != sizeof metrics) {
    metrics = RunMetrics{};
    set_error(&metrics, describe_exit(status));
    return metrics;
  }
  metrics.peak_rss_mb = static_cast<double>(usage.ru_maxrss) / kKibPerMib;  // ru_maxrss is in KiB
  metrics.pipeline_rss_mb = metrics.peak_rss_mb - metrics.rss_start_mb;
  return metrics;
}

}  // namespace uno::bench
