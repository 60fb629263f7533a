// The replacement lives in its own translation unit: inlined next to a
// new-expression, GCC would flag free() on operator new's pointer
// (-Wmismatched-new-delete) although both come from malloc here.
#include "counting_allocator.hpp"

#include <atomic>
#include <cstdlib>
#include <new>

namespace {
std::atomic<long> g_heap_allocations{0};
}  // namespace

void* operator new(std::size_t size) {
  g_heap_allocations.fetch_add(1, std::memory_order_relaxed);
  if (void* p = std::malloc(size == 0 ? 1 : size)) return p;
  throw std::bad_alloc();
}
void operator delete(void* p) noexcept { std::free(p); }
void operator delete(void* p, std::size_t) noexcept { std::free(p); }

namespace uno::test {

long heap_allocation_count() { return g_heap_allocations.load(std::memory_order_relaxed); }

}  // namespace uno::test
