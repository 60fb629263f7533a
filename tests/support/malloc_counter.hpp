// Counts every malloc-family call of the whole test binary — C++ new,
// libpng, libjpeg, the C library — to check that a path stays off the heap
// entirely. Link uno_malloc_counter into the test: it interposes malloc,
// calloc, realloc and aligned_alloc (malloc_counter.cpp), which glibc
// allows. Sanitizer runtimes own malloc themselves, so under ASan/TSan
// nothing is interposed and kMallocCounted says so: skip, don't pass.
#pragma once

#include <cstddef>

namespace uno::test {

#if defined(__SANITIZE_ADDRESS__) || defined(__SANITIZE_THREAD__)
inline constexpr bool kMallocCounted = false;
#else
inline constexpr bool kMallocCounted = true;
#endif

// malloc-family calls since the program started (0 forever when !kMallocCounted).
std::size_t malloc_count();

}  // namespace uno::test
