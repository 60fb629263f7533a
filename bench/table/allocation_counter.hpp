// Heap allocations made while counting is switched on, by any code in the
// process (uno, libstdc++, OpenCV, libpng): allocation_counter.cpp replaces
// glibc's malloc family in the uno_bench executable, and libstdc++'s
// operator new allocates through malloc, so C and C++ allocations are both
// seen and neither is counted twice.
#pragma once

#include <cstdint>

namespace uno::bench {

// Counting is off at start; uno_bench switches it on only around the frames
// after warm-up.
void set_allocation_counting(bool on);
std::uint64_t allocation_count();

// True when the replacement is the malloc the process actually calls (it is
// not under a static link or a sanitizer that brings its own allocator).
bool allocation_counter_works();

}  // namespace uno::bench
