#include "cli/source_factory.hpp"

#include <filesystem>

#include "uno/dataset.hpp"
#include "uno/synthetic.hpp"

namespace uno::cli {
namespace {

constexpr const char* kSyntheticPrefix = "synthetic:";
// The embedded default: forward car motion through a street canyon, the
// sequence most users of a VO library try first.
constexpr MotionProfile kDefaultProfile = MotionProfile::kCar;

Result<OpenedSource> open_synthetic(MotionProfile profile) {
  SyntheticConfig config;
  config.profile = profile;
  auto sequence = SyntheticSequence::create(config);
  if (!sequence) return sequence.error();
  OpenedSource opened;
  opened.groundtruth = (*sequence)->groundtruth();
  opened.source = std::move(*sequence);
  return opened;
}

}  // namespace

Result<OpenedSource> open_source(const std::string& spec, const SourceOptions& options) {
  if (spec.empty()) return open_synthetic(kDefaultProfile);
  if (spec.rfind(kSyntheticPrefix, 0) == 0) {
    auto profile = parse_motion_profile(spec.substr(std::string(kSyntheticPrefix).size()));
    if (!profile) return profile.error();
    return open_synthetic(*profile);
  }
  if (!std::filesystem::exists(spec)) return input_error("source '" + spec + "' does not exist");
  if (std::filesystem::is_directory(spec)) {
    DatasetOptions dataset_options;
    dataset_options.calib_path = options.calib_path;
    auto dataset = open_dataset(spec, dataset_options);
    if (!dataset) return dataset.error();
    OpenedSource opened;
    opened.source = std::move(dataset->source);
    opened.groundtruth = std::move(dataset->groundtruth);
    return opened;
  }
  return input_error("source '" + spec +
                     "' is neither a dataset folder nor synthetic:PROFILE (replay logs and cameras come with later releases)");
}

}  // namespace uno::cli
