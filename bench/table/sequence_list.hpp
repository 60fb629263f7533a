// The sequences uno_bench replays: every dataset folder under the data
// directory, then the project's synthetic sequences.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "uno/tools/synthetic.hpp"

namespace uno::bench {

struct SequenceSpec {
  std::string name;                      // table label: folder name or "synthetic:car"
  std::filesystem::path dir;             // dataset folder; empty for a synthetic sequence
  std::optional<MotionProfile> profile;  // set for a synthetic sequence
};

struct SequenceList {
  std::vector<SequenceSpec> sequences;
  std::string note;  // why no shared sequence is listed, when none is
};

// Dataset folders in name order (anything open_dataset() recognises), then
// synthetic:car, synthetic:drone, synthetic:handheld.
SequenceList list_sequences(const std::filesystem::path& data_dir);

}  // namespace uno::bench
