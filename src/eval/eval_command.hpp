// `uno eval`: compare an estimated trajectory file with ground truth.
//
//   uno eval EST GT [--format tum|kitti] [--no-scale] [--rpe-delta N]
//                   [--max-dt SECONDS] [--plot FILE.svg]
//
// The last line written to `out` on success is ate_summary_line(); tools
// parse it. Exit codes: 0 ok, 2 usage, 3 input (unreadable or malformed
// file, fewer than 3 matched poses), 4 runtime (e.g. a write failed).
#pragma once

#include <cstdio>

namespace uno {

// argv[0] is the subcommand name ("eval"); returns the process exit code.
int eval_command(int argc, const char* const* argv, std::FILE* out, std::FILE* err);

}  // namespace uno
