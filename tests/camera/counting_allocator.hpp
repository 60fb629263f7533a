// A global allocator that counts, linked into test_camera only, so tests can
// check that hot paths stay off the heap.
#pragma once

namespace uno::test {

// Calls of the global operator new since the program started.
long heap_allocation_count();

}  // namespace uno::test
