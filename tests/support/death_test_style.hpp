// Death tests in the "threadsafe" style: the child re-executes the test
// binary instead of running on from fork(). That also works under
// qemu-user (the cross builds' ctest), where a child forked in the default
// style spins and never finishes. Call first thing in each death test.
#pragma once

#include <gtest/gtest.h>

namespace uno::test {

inline void use_threadsafe_death_tests() { GTEST_FLAG_SET(death_test_style, "threadsafe"); }

}  // namespace uno::test
