// Outputs that must not destroy their own inputs. A command names its
// outputs and inputs on one command line, where a slip of the shell
// (`--out SEQ/groundtruth.txt`, `--plot GT`, SOURCE and OUT swapped) would
// otherwise replace a dataset's file or a ground truth with a result.
// Paths are compared by filesystem identity (symbolic and hard links,
// `./x` and `x`), not only by name.
#pragma once

#include <string>

#include "uno/result.hpp"

namespace uno::io {

// A usage error when writing `output` would replace `input` or part of it:
//   - `output` is `input` itself;
//   - `input` is a folder (a dataset) and `output` an existing entry inside
//     it (its groundtruth.txt, times.txt, calib.txt, an image);
//   - `output` is an existing folder holding `input` (a folder output is
//     replaced whole when published, io/partial_output.hpp).
// `what` names the output in the message ("--out", "--plot"). An empty
// path, or an input that is not a file (synthetic:car), never conflicts.
Status refuse_overwriting_input(const std::string& output, const std::string& input, const std::string& what);

}  // namespace uno::io
