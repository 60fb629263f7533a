// glibc resolves malloc to the first definition in link order, so defining
// it here wins over libc's; the __libc_* entry points reach the real one.
#include "malloc_counter.hpp"

#include <atomic>

namespace {
std::atomic<std::size_t> g_malloc_calls{0};  // test instrumentation only
}  // namespace

namespace uno::test {
std::size_t malloc_count() { return g_malloc_calls.load(std::memory_order_relaxed); }
}  // namespace uno::test

#if !defined(__SANITIZE_ADDRESS__) && !defined(__SANITIZE_THREAD__)
namespace {
void note_call() { g_malloc_calls.fetch_add(1, std::memory_order_relaxed); }
}  // namespace

extern "C" {
void* __libc_malloc(std::size_t size);
void* __libc_calloc(std::size_t n, std::size_t size);
void* __libc_realloc(void* p, std::size_t size);
void* __libc_memalign(std::size_t alignment, std::size_t size);

void* malloc(std::size_t size) {
  note_call();
  return __libc_malloc(size);
}
void* calloc(std::size_t n, std::size_t size) {
  note_call();
  return __libc_calloc(n, size);
}
void* realloc(void* p, std::size_t size) {
  note_call();
  return __libc_realloc(p, size);
}
void* aligned_alloc(std::size_t alignment, std::size_t size) {
  note_call();
  return __libc_memalign(alignment, size);
}
}
#endif
