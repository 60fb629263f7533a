// Counts C++ heap allocations made by a test binary, to check that hot paths
// stay off the heap. Link uno_allocation_counter into the test: it replaces
// the global operator new (allocation_counter.cpp).
#pragma once

#include <cstddef>

namespace uno::test {

// Calls of any global operator new since the program started.
std::size_t allocation_count();

}  // namespace uno::test
