// A camera run that ended early (Ctrl-C, the camera unplugged) keeps what
// it had: the summary counts its frames, and every pose is in the file.
// Shared by the V4L2 and libcamera VM suites.
#pragma once

#include <cstdio>
#include <string>

#include <gtest/gtest.h>

#include "cli/cli_runner.hpp"

namespace uno::test {

inline void expect_every_pose_written(const CommandResult& result, const std::string& trajectory, const char* label) {
  const SummaryCounts counts = summary_counts(result.output);
  ASSERT_TRUE(counts.found) << result.output;
  EXPECT_GT(counts.frames, 0U);
  EXPECT_EQ(line_count(read_file(trajectory)), counts.with_pose) << "every pose so far is in the file";
  std::printf("%s: %llu frames, %llu with pose\n", label, counts.frames, counts.with_pose);
}

}  // namespace uno::test
