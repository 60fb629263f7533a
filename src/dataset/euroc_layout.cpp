// EuRoC ASL: mav0/cam0/data.csv ("#timestamp [ns],filename") naming images
// under mav0/cam0/data/, mav0/cam0/sensor.yaml (intrinsics and T_BS), and
// optionally mav0/state_groundtruth_estimate0/data.csv, the body (IMU)
// poses, which are turned into camera poses: T_world_cam = T_world_body *
// T_body_cam.
#include <array>
#include <string>
#include <string_view>
#include <utility>

#include "dataset/dataset_parts.hpp"
#include "dataset/decimal_time.hpp"
#include "dataset/layout_readers.hpp"
#include "dataset/times_file.hpp"
#include "io/text_lines.hpp"

namespace uno::dataset {
namespace {

// timestamp, p_RS_R (x y z), q_RS (w x y z), then velocity and biases,
// which the camera ground truth does not need.
constexpr std::size_t kGroundtruthPoseFields = 8;

Result<std::vector<ImageEntry>> read_camera_list(const std::filesystem::path& cam_dir) {
  return read_image_list(cam_dir / "data.csv", cam_dir / "data", parse_integer_ns, "timestamp_ns,filename");
}

using PoseFields = std::array<std::string_view, kGroundtruthPoseFields>;

Result<SE3> parse_body_pose(const PoseFields& fields) {
  double values[kGroundtruthPoseFields - 1];
  for (std::size_t i = 1; i < kGroundtruthPoseFields; ++i) {
    if (!io::parse_finite_double(fields[i], &values[i - 1])) {
      std::string message = "'";  // piecewise: GCC 12's -Wrestrict misfires on "'" + std::string
      message.append(fields[i]).append("' is not a finite number");
      return input_error(std::move(message));
    }
  }
  const Vec3 p_world_body(values[0], values[1], values[2]);
  const Quat q_world_body(values[3], values[4], values[5], values[6]);  // w x y z
  if (q_world_body.norm() == 0.0) return input_error("zero quaternion");
  return SE3(q_world_body, p_world_body);
}

Result<Trajectory> read_body_groundtruth(const std::filesystem::path& path, const SE3& T_body_cam) {
  auto text = read_index_text(path);
  if (!text) return text.error();
  const std::vector<io::TextLine> lines = io::data_lines(*text, io::Comments::kWholeLine);
  Trajectory trajectory;
  trajectory.reserve(lines.size());
  PoseFields fields;
  for (const io::TextLine& line : lines) {
    const std::string where = io::location(path.string(), line.number);
    if (io::split_fields(line.text, fields) < static_cast<int>(kGroundtruthPoseFields)) {
      return input_error(where + "expected timestamp_ns, p_RS_R xyz, q_RS wxyz");
    }
    auto t_ns = parse_integer_ns(fields[0]);
    if (!t_ns) return input_error(where + t_ns.error().message);
    if (!trajectory.empty()) UNO_TRY(check_increasing(trajectory.back().t_ns, *t_ns, path, line.number));
    auto T_world_body = parse_body_pose(fields);
    if (!T_world_body) return input_error(where + T_world_body.error().message);
    trajectory.push_back({*t_ns, *T_world_body * T_body_cam});
  }
  return trajectory;
}

Status attach_euroc_groundtruth(const std::filesystem::path& mav0, const std::filesystem::path& sensor_yaml,
                                Dataset* dataset) {
  const auto path = mav0 / "state_groundtruth_estimate0" / "data.csv";
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return ok_status();
  if (!std::filesystem::is_regular_file(sensor_yaml, ec)) return input_error("missing file " + sensor_yaml.string());
  auto T_body_cam = load_euroc_T_body_cam(sensor_yaml.string());
  if (!T_body_cam) return T_body_cam.error();
  auto trajectory = read_body_groundtruth(path, *T_body_cam);
  if (!trajectory) return trajectory.error();
  dataset->groundtruth = std::move(*trajectory);
  dataset->groundtruth_path = path.string();
  return ok_status();
}

}  // namespace

Result<Dataset> open_euroc_layout(const std::filesystem::path& dir, const DatasetOptions& options) {
  const auto mav0 = euroc_mav0_dir(dir);
  const auto cam_dir = mav0 / "cam0";
  const auto sensor_yaml = cam_dir / "sensor.yaml";
  auto frames = read_camera_list(cam_dir);
  if (!frames) return frames.error();

  auto camera_override = calibration_override(options, frames->front().path);
  if (!camera_override) return camera_override.error();
  auto camera = *camera_override ? Result<Camera>(**camera_override) : load_calibration_file(sensor_yaml, {});
  if (!camera) return camera.error();

  auto dataset = make_dataset(DatasetLayout::kEuroc, dir, *camera, std::move(*frames));
  if (!dataset) return dataset.error();
  UNO_TRY(attach_euroc_groundtruth(mav0, sensor_yaml, &*dataset));
  return dataset;
}

}  // namespace uno::dataset
