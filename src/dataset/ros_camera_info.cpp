#include "dataset/ros_camera_info.hpp"

#include <array>
#include <optional>
#include <vector>

#include "dataset/ros_cursor.hpp"
#include "io/distortion_model.hpp"

namespace uno::dataset {
namespace {

// A bound on D's length: OpenCV's longest model has 14 coefficients.
constexpr std::uint32_t kMaxRosDistortionCoeffs = 14;

}  // namespace

Result<CameraIntrinsics> decode_ros_camera_info(std::span<const std::uint8_t> message, const std::string& where) {
  RosCursor c(message);
  TimeNs stamp_ns = 0;
  std::uint32_t height = 0, width = 0, d_count = 0;
  std::string_view model;
  if (!c.header(&stamp_ns) || !c.u32(&height) || !c.u32(&width) || !c.text(&model) || !c.u32(&d_count) ||
      d_count > kMaxRosDistortionCoeffs) {
    return input_error(where + ": a CameraInfo message that ends early (corrupt)");
  }
  std::vector<double> d(d_count);
  std::array<double, 9> k{};
  bool ok = true;
  for (double& v : d) ok = ok && c.f64(&v);
  for (double& v : k) ok = ok && c.f64(&v);
  if (!ok) return input_error(where + ": a CameraInfo message that ends early (corrupt)");
  if (k[1] != 0 || k[3] != 0 || k[6] != 0 || k[7] != 0 || k[8] != 1) {
    return input_error(where + ": CameraInfo K is not a pinhole matrix without skew");
  }
  CameraIntrinsics intrinsics;
  intrinsics.width = static_cast<int>(width);
  intrinsics.height = static_cast<int>(height);
  intrinsics.fx = k[0];
  intrinsics.cx = k[2];
  intrinsics.fy = k[4];
  intrinsics.cy = k[5];
  const auto family = model.empty() && d.empty() ? std::optional(io::DistortionFamily::kNone)
                                                 : io::distortion_family_from_name(model);
  std::string problem;
  if (!family || !io::assign_distortion(*family, d, &intrinsics, &problem)) {
    return input_error(where + ": CameraInfo distortion '" + std::string(model) + "' with " + std::to_string(d.size()) +
                       " coefficients: " + (family ? problem : std::string("not a model uno has")));
  }
  return intrinsics;
}

}  // namespace uno::dataset
