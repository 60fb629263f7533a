// Where the build put things the tests use: the tests' build folder (their
// scratch folders go under it) and the built `uno` (the CLI tests run it).
// Defined in build_paths.cpp, the one test file CMake gives these absolute
// paths, for the reason data_dir.hpp gives: every other test object then
// stays the same in a clone in another folder, and comes from the cache.
#pragma once

namespace uno::test {

const char* test_binary_dir();
const char* cli_path();

}  // namespace uno::test
