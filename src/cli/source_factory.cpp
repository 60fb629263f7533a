#include "cli/source_factory.hpp"

#include <filesystem>

#include "cli/camera_source.hpp"
#include "dataset/rosbag_source.hpp"
#include "io/unolog_format.hpp"
#include "io/unolog_reader.hpp"
#include "uno/tools/calibration_io.hpp"
#include "uno/tools/dataset.hpp"
#include "uno/tools/synthetic.hpp"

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

bool has_unolog_extension(const std::string& path) {
  return std::filesystem::path(path).extension() == io::kUnologExtension;
}

// A pipe or FIFO (`cat x.unolog | uno run /dev/stdin`) is read once:
// sniffing its magic would consume the first bytes. Of the file sources
// only a replay log is read front to back without seeking (a bag seeks,
// a dataset is a folder), so a stream is read as one.
bool is_stream(const std::string& path) {
  std::error_code ec;
  const auto type = std::filesystem::status(path, ec).type();
  return type == std::filesystem::file_type::fifo || type == std::filesystem::file_type::character ||
         type == std::filesystem::file_type::socket;
}

Result<OpenedSource> open_replay_log(const std::string& path, const SourceOptions& options) {
  auto reader = io::UnologReader::open(path);
  if (!reader) return reader.error();
  if (!options.calib_path.empty()) {
    // The log's size is the hint: formats without a size (KITTI) take it,
    // formats with one must agree.
    const Camera& recorded = (*reader)->camera();
    auto camera = load_calibration(options.calib_path, ImageSize{recorded.width(), recorded.height()});
    if (!camera) return camera.error();
    UNO_TRY((*reader)->use_calibration(*camera));
  }
  OpenedSource opened;
  opened.source = std::move(*reader);
  return opened;
}

// A bag's own calibration: its sensor_msgs/CameraInfo topic; without one, --calib is needed.
Result<Camera> bag_calibration(const dataset::RosbagSource& bag, const std::string& path) {
  auto info = bag.camera_info();
  if (!info) return info.error();
  if (!*info) {
    return usage_error(path + ": a ROS bag without a sensor_msgs/CameraInfo topic needs --calib FILE (calib.txt, " +
                       "Kalibr or OpenCV YAML, ...) for its " + std::to_string(bag.first_width()) + "x" +
                       std::to_string(bag.first_height()) + " images");
  }
  auto camera = Camera::create(**info);
  if (!camera) return Error{camera.error().code, path + ": " + bag.camera_info_topic() + ": " + camera.error().message};
  return camera;
}

// The calibration: --calib, else the bag's CameraInfo; either must be for the images' size.
Result<OpenedSource> open_rosbag(const std::string& path, const SourceOptions& options) {
  auto bag = dataset::RosbagSource::open(path, options.image_topic);
  if (!bag) return bag.error();
  auto camera = options.calib_path.empty()
                    ? bag_calibration(**bag, path)
                    : load_calibration(options.calib_path, ImageSize{(*bag)->first_width(), (*bag)->first_height()});
  if (!camera) return camera.error();
  UNO_TRY((*bag)->use_calibration(*camera));
  OpenedSource opened;
  opened.source = std::move(*bag);
  return opened;
}

}  // namespace

Result<OpenedSource> open_source(const std::string& spec, const SourceOptions& options) {
  if (is_camera_spec(spec)) return open_camera(spec, options);
  if (options.camera.any()) return usage_error("--pixel-format, --size and --fps are for cameras (/dev/videoN, libcamera:ID) only");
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
  // By extension, so that a damaged log says what is wrong with it, or by
  // magic, so that a log renamed on its way still replays.
  if (is_stream(spec)) {
    auto opened = open_replay_log(spec, options);
    if (!opened) return Error{opened.error().code, opened.error().message + " (a pipe carries a replay log only)"};
    return opened;
  }
  if (has_unolog_extension(spec) || io::looks_like_unolog(spec)) return open_replay_log(spec, options);
  if (!options.image_topic.empty() && !dataset::looks_like_rosbag(spec))
    return usage_error("--image-topic is for ROS bags (FILE.bag) only");
  if (dataset::looks_like_rosbag(spec)) return open_rosbag(spec, options);
  return input_error("source '" + spec +
                     "' is neither a dataset folder, a replay log (.unolog), a ROS bag (.bag) nor synthetic:PROFILE "
                     "nor a camera (/dev/videoN, libcamera:ID)");
}

void print_skipped_frames(std::FILE* out, const FrameSource& source) {
  const std::uint64_t skipped = source.frames_skipped();
  if (skipped == 0) return;
  std::fprintf(out, "source: skipped %llu corrupt frame%s (flagged by the driver, short or undecodable)\n",
               static_cast<unsigned long long>(skipped), skipped == 1 ? "" : "s");
}

}  // namespace uno::cli
