// A perturbed copy of a sequence in the shared layout (calib.txt,
// times.txt, images/, groundtruth.txt): every step-th frame, each passed
// through a caller's perturbation, with the calibration and the ground
// truth copied unchanged (the evaluation pairs estimates with ground truth
// by time, so the extra rows do no harm). `uno perturb` and the hard
// evaluation set (bench/hard_set) both write through here.
#pragma once

#include <functional>
#include <string>

#include "uno/image.hpp"
#include "uno/result.hpp"

namespace uno::perturb {

// Perturbs kept frame `kept_index` of `kept_count` in place and says what
// it did (one word or "none"; written to OUT/perturbations.txt).
using FramePerturbation = std::function<std::string(int kept_index, int kept_count, Image& image)>;

// A folder in the shared layout, or synthetic:PROFILE rendered (with the
// profile's defaults) into render_dir first. The folder to read.
Result<std::string> resolve_source(const std::string& source, const std::string& render_dir);

// Writes in_dir's every step-th frame into out_dir (which must not exist
// unless replace is set, then it is emptied first). The number of frames written.
Result<int> write_perturbed_sequence(const std::string& in_dir, const std::string& out_dir, int step, bool replace,
                                     const FramePerturbation& perturbation);

}  // namespace uno::perturb
