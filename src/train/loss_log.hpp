// The loss curves of a run: a CSV of every logged step and an SVG drawing
// of them, both rewritten whole (through a temp file and a rename) so that
// a reader never sees half a file.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "train/trainer.hpp"
#include "uno/result.hpp"

namespace uno::train {

// step,total,photometric,geometric,smoothness,auto_masked
Status write_loss_csv(const std::string& path, std::span<const HistoryRow> rows);

// Total, photometric and geometric loss against the step.
Status write_loss_svg(const std::string& path, std::span<const HistoryRow> rows);

// Appends "step,seconds_per_step" (the machine's speed, kept apart from the
// deterministic loss log).
Status append_timing(const std::string& path, std::int64_t step, double seconds_per_step);

}  // namespace uno::train
