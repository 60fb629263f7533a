// The replacement forwards to glibc's own entry points (__libc_malloc and
// friends, exported for exactly this purpose), so nothing but the counter
// changes. It lives in its own translation unit so that no caller can see
// through it and pair a new-expression with free() (-Wmismatched-new-delete).
#include "malloc_counter.hpp"

#include <atomic>
#include <cerrno>
#include <cstddef>
#include <cstdlib>
#include <vector>

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t count, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);
void __libc_free(void* p);
}

namespace {
// Relaxed atomics: a counter, not a synchronisation point; OpenCV and the
// pipeline may allocate from worker threads.
std::atomic<bool> g_counting{false};
std::atomic<std::uint64_t> g_allocations{0};

[[maybe_unused]] void count_one() {  // unused without the replacement
  if (g_counting.load(std::memory_order_relaxed)) g_allocations.fetch_add(1, std::memory_order_relaxed);
}
}  // namespace

namespace uno::support {

void set_malloc_counting(bool on) { g_counting.store(on, std::memory_order_relaxed); }
std::uint64_t malloc_count() { return g_allocations.load(std::memory_order_relaxed); }

bool malloc_counter_active() {
  const std::uint64_t before = malloc_count();
  set_malloc_counting(true);
  // A vector whose size the optimiser cannot know: a new/delete pair of
  // constant size may legally be elided (C++14 [expr.new]).
  volatile std::size_t n = 16;
  std::vector<int> probe(n);
  set_malloc_counting(false);
  return !probe.empty() && malloc_count() > before;
}

}  // namespace uno::support

// A sanitizer runtime brings its own malloc, which this replacement would
// bypass (and then free its pointers with glibc's): under ASan/TSan there is
// no replacement, and malloc_counter_active() says so.
#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
// glibc declares these noexcept (__THROW) for C++; the definitions must match.
extern "C" {

void* malloc(std::size_t size) noexcept {
  count_one();
  return __libc_malloc(size);
}
void* calloc(std::size_t count, std::size_t size) noexcept {
  count_one();
  return __libc_calloc(count, size);
}
void* realloc(void* p, std::size_t size) noexcept {
  count_one();
  return __libc_realloc(p, size);
}
void free(void* p) noexcept { __libc_free(p); }
void* memalign(std::size_t alignment, std::size_t size) noexcept {
  count_one();
  return __libc_memalign(alignment, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) noexcept {
  count_one();
  return __libc_memalign(alignment, size);
}
int posix_memalign(void** out, std::size_t alignment, std::size_t size) noexcept {
  // POSIX: a power of two multiple of sizeof(void*).
  if (alignment % sizeof(void*) != 0 || (alignment & (alignment - 1)) != 0) return EINVAL;
  count_one();
  void* p = __libc_memalign(alignment, size);
  if (p == nullptr) return ENOMEM;
  *out = p;
  return 0;
}

}  // extern "C"
#endif  // no sanitizer runtime
