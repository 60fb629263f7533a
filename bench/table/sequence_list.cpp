#include "sequence_list.hpp"

#include <algorithm>
#include <array>
#include <system_error>

#include "uno/tools/dataset.hpp"

namespace uno::bench {
namespace {

constexpr std::array kSyntheticProfiles = {MotionProfile::kCar, MotionProfile::kDrone, MotionProfile::kHandheld};

std::vector<SequenceSpec> shared_sequences(const std::filesystem::path& data_dir, std::error_code* ec) {
  std::vector<SequenceSpec> found;
  for (const auto& entry : std::filesystem::directory_iterator(data_dir, *ec)) {
    if (!entry.is_directory() || !looks_like_dataset(entry.path().string())) continue;
    found.push_back({entry.path().filename().string(), entry.path(), std::nullopt});
  }
  std::sort(found.begin(), found.end(), [](const auto& a, const auto& b) { return a.name < b.name; });
  return found;
}

}  // namespace

SequenceList list_sequences(const std::filesystem::path& data_dir) {
  SequenceList list;
  std::error_code ec;
  list.sequences = shared_sequences(data_dir, &ec);
  if (ec) {
    list.note = "no shared sequences: cannot read " + data_dir.string() + " (" + ec.message() + "; set UNO_DATA_DIR)";
  } else if (list.sequences.empty()) {
    list.note = "no shared sequences: no dataset folder in " + data_dir.string() + " (set UNO_DATA_DIR)";
  }
  for (const MotionProfile profile : kSyntheticProfiles) {
    list.sequences.push_back({std::string("synthetic:") + to_string(profile), {}, profile});
  }
  return list;
}

}  // namespace uno::bench
