// `uno run --expert-plot FILE.svg`: the expert usage as the paper's
// Figure 8: for each translation bin and each rotation bin, a bar split by
// the share of pairs each expert was chosen on, with the pair count on top.
#pragma once

#include <string>

#include "uno/expert_usage.hpp"
#include "uno/result.hpp"

namespace uno::cli {

std::string expert_plot_svg(const ExpertUsage& usage);
// kInput naming the file when it cannot be written.
Status write_expert_plot(const ExpertUsage& usage, const std::string& path);

}  // namespace uno::cli
