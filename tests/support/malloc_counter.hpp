// Counts malloc-family calls made while counting is switched on, by any code
// in the process (uno, libstdc++, libpng, OpenCV): malloc_counter.cpp
// replaces glibc's malloc family in the executable it is linked into
// (uno_malloc_counter), and libstdc++'s operator new allocates through
// malloc, so C and C++ allocations are both seen and neither is counted
// twice. Used by the no-heap tests and by uno_bench.
#pragma once

#include <cstdint>

namespace uno::support {

// Counting is off at start; callers switch it on around the code under test.
void set_malloc_counting(bool on);
std::uint64_t malloc_count();

// True when the replacement is the malloc the process actually calls. Not
// under ASan/TSan, whose runtime owns malloc (the replacement is compiled
// out there): callers skip rather than report a count of zero.
bool malloc_counter_active();

}  // namespace uno::support
