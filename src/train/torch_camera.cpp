#include "train/torch_camera.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "camera/kannala_brandt_model.hpp"
#include "camera/radtan_model.hpp"

namespace uno::train {
namespace {

// Points closer than this to the image plane z = 0 count as behind the
// camera: their projection would be numerically meaningless.
constexpr double kMinDepth = 1e-6;
// Below this squared radius the fisheye's theta_d / r is taken as its limit
// 1 / z (the closed form divides 0 by 0 on the axis).
constexpr double kAxisRadius2 = 1e-20;
constexpr int kNewtonSteps = 30;
constexpr double kAcceptResidual = 1e-9;

torch::Tensor row(const torch::Tensor& t, int i) { return t.select(1, i).unsqueeze(1); }

// The double-precision coefficients as scalars in the tensor's dtype.
double dist(const CameraIntrinsics& k, int i) { return k.dist[static_cast<std::size_t>(i)]; }

double kb_theta_d(const CameraIntrinsics& k, double theta) {
  return camera::kb_theta_d(camera::kannala_brandt_coeffs(k), theta, nullptr);
}

}  // namespace

TorchCamera::TorchCamera(const CameraIntrinsics& intrinsics) : k_(intrinsics) {
  switch (k_.type) {
    case CameraModelType::kPinhole: max_valid_radius_ = std::numeric_limits<double>::infinity(); break;
    case CameraModelType::kRadTan: max_valid_radius_ = camera::radtan_max_radius(camera::radtan_coeffs(k_)); break;
    case CameraModelType::kKannalaBrandt:
      max_valid_radius_ = camera::kb_max_theta(camera::kannala_brandt_coeffs(k_));
      break;
  }
}

// Image-plane point -> distorted image-plane point (pinhole, radtan).
torch::Tensor TorchCamera::distort_plane(const torch::Tensor& x, const torch::Tensor& y, torch::Tensor* valid) const {
  if (k_.type == CameraModelType::kPinhole) return torch::cat({x, y}, 1);
  const double k1 = dist(k_, 0), k2 = dist(k_, 1), p1 = dist(k_, 2), p2 = dist(k_, 3), k3 = dist(k_, 4);
  const auto x2 = x * x;
  const auto y2 = y * y;
  const auto xy2 = 2 * x * y;
  const auto r2 = x2 + y2;
  const auto radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
  const auto xd = x * radial + p1 * xy2 + p2 * (r2 + 2 * x2);
  const auto yd = y * radial + p1 * (r2 + 2 * y2) + p2 * xy2;
  // The domain of uno::Camera: inside the fold and with a positive Jacobian.
  const auto dradial = k1 + r2 * (2 * k2 + r2 * 3 * k3);
  const auto off = xy2 * dradial + 2 * (p1 * x + p2 * y);
  const auto j00 = radial + 2 * x2 * dradial + 2 * p1 * y + 6 * p2 * x;
  const auto j11 = radial + 2 * y2 * dradial + 6 * p1 * y + 2 * p2 * x;
  *valid = *valid & (r2 < max_valid_radius_ * max_valid_radius_) & (j00 * j11 - off * off > 0);
  return torch::cat({xd, yd}, 1);
}

CameraPoints TorchCamera::project(const torch::Tensor& p_cam) const {
  const auto X = row(p_cam, 0);
  const auto Y = row(p_cam, 1);
  const auto Z = row(p_cam, 2);
  torch::Tensor plane;
  torch::Tensor valid;
  if (k_.type == CameraModelType::kKannalaBrandt) {
    const auto r2 = X * X + Y * Y;
    const auto off_axis = r2 > kAxisRadius2;
    const auto r = torch::sqrt(torch::where(off_axis, r2, torch::ones_like(r2)));
    const auto theta = torch::atan2(r, Z);
    const auto t = theta * theta;
    const auto theta_d = theta * (1 + t * (dist(k_, 0) + t * (dist(k_, 1) + t * (dist(k_, 2) + t * dist(k_, 3)))));
    valid = (theta < max_valid_radius_) & (off_axis | (Z > kMinDepth));
    const auto z_safe = torch::where(Z > kMinDepth, Z, torch::ones_like(Z));
    const auto s = torch::where(off_axis, theta_d / r, 1 / z_safe);
    plane = torch::cat({X * s, Y * s}, 1);
  } else {
    valid = Z > kMinDepth;
    const auto z_safe = torch::where(valid, Z, torch::ones_like(Z));
    plane = distort_plane(X / z_safe, Y / z_safe, &valid);
  }
  const auto u = k_.fx * row(plane, 0) + k_.cx;
  const auto v = k_.fy * row(plane, 1) + k_.cy;
  return {torch::cat({u, v}, 1), valid};
}

torch::Tensor TorchCamera::undistort_radtan(const torch::Tensor& xd, const torch::Tensor& yd,
                                            torch::Tensor* valid) const {
  // Newton's method from the distorted point, pulled inside the fold when
  // it lies beyond (uno::Camera starts from the same point).
  const auto norm = torch::sqrt(xd * xd + yd * yd);
  const auto pull = torch::where(norm >= max_valid_radius_, 0.5 * max_valid_radius_ / norm, torch::ones_like(norm));
  auto x = xd * pull;
  auto y = yd * pull;
  const double k1 = dist(k_, 0), k2 = dist(k_, 1), p1 = dist(k_, 2), p2 = dist(k_, 3), k3 = dist(k_, 4);
  torch::Tensor ex, ey, det;
  for (int it = 0; it <= kNewtonSteps; ++it) {
    const auto x2 = x * x, y2 = y * y, xy2 = 2 * x * y, r2 = x2 + y2;
    const auto radial = 1 + r2 * (k1 + r2 * (k2 + r2 * k3));
    ex = x * radial + p1 * xy2 + p2 * (r2 + 2 * x2) - xd;
    ey = y * radial + p1 * (r2 + 2 * y2) + p2 * xy2 - yd;
    const auto dradial = k1 + r2 * (2 * k2 + r2 * 3 * k3);
    const auto off = xy2 * dradial + 2 * (p1 * x + p2 * y);
    const auto j00 = radial + 2 * x2 * dradial + 2 * p1 * y + 6 * p2 * x;
    const auto j11 = radial + 2 * y2 * dradial + 6 * p1 * y + 2 * p2 * x;
    det = j00 * j11 - off * off;
    if (it == kNewtonSteps) break;
    x = x - (j11 * ex - off * ey) / det;
    y = y - (j00 * ey - off * ex) / det;
  }
  const auto residual = torch::sqrt(ex * ex + ey * ey);
  *valid = (residual <= kAcceptResidual * (1 + norm)) & (x * x + y * y < max_valid_radius_ * max_valid_radius_) &
           (det > 0);
  return torch::cat({x, y, torch::ones_like(x)}, 1);
}

torch::Tensor TorchCamera::undistort_kannala_brandt(const torch::Tensor& xd, const torch::Tensor& yd,
                                                    torch::Tensor* valid) const {
  const double k1 = dist(k_, 0), k2 = dist(k_, 1), k3 = dist(k_, 2), k4 = dist(k_, 3);
  const double max_theta = max_valid_radius_;
  const auto theta_d = torch::sqrt(xd * xd + yd * yd);
  // theta_d grows on [0, max_theta): Newton's method kept inside it.
  auto theta = torch::clamp(theta_d, 0.0, 0.5 * max_theta);
  torch::Tensor residual;
  for (int it = 0; it <= kNewtonSteps; ++it) {
    const auto t = theta * theta;
    residual = theta * (1 + t * (k1 + t * (k2 + t * (k3 + t * k4)))) - theta_d;
    if (it == kNewtonSteps) break;
    const auto slope = 1 + t * (3 * k1 + t * (5 * k2 + t * (7 * k3 + t * 9 * k4)));
    theta = torch::clamp(theta - residual / slope, 0.0, max_theta);
  }
  *valid = (theta_d < kb_theta_d(k_, max_theta)) & (residual.abs() <= kAcceptResidual * (1 + theta_d)) &
           (theta < 0.5 * std::numbers::pi);
  const auto on_axis = theta_d == 0;
  const auto scale = torch::where(on_axis, torch::ones_like(theta_d),
                                  torch::tan(theta) / torch::where(on_axis, torch::ones_like(theta_d), theta_d));
  return torch::cat({xd * scale, yd * scale, torch::ones_like(xd)}, 1);
}

CameraPoints TorchCamera::unproject(const torch::Tensor& uv) const {
  const auto uv64 = uv.to(torch::kFloat64);
  const auto xd = (row(uv64, 0) - k_.cx) / k_.fx;
  const auto yd = (row(uv64, 1) - k_.cy) / k_.fy;
  torch::Tensor valid = torch::ones_like(xd, torch::kBool);
  torch::Tensor rays;
  switch (k_.type) {
    case CameraModelType::kPinhole: rays = torch::cat({xd, yd, torch::ones_like(xd)}, 1); break;
    case CameraModelType::kRadTan: rays = undistort_radtan(xd, yd, &valid); break;
    case CameraModelType::kKannalaBrandt: rays = undistort_kannala_brandt(xd, yd, &valid); break;
  }
  valid = valid & torch::isfinite(rays).all(1, true);
  return {torch::where(valid, rays, torch::zeros_like(rays)).to(uv.scalar_type()), valid};
}

CameraPoints TorchCamera::pixel_rays() const {
  const auto options = torch::TensorOptions().dtype(torch::kFloat64);
  const auto v = torch::arange(k_.height, options).view({-1, 1}).expand({k_.height, k_.width});
  const auto u = torch::arange(k_.width, options).view({1, -1}).expand({k_.height, k_.width});
  const auto uv = torch::stack({u.reshape(-1), v.reshape(-1)}, 0).unsqueeze(0);
  auto rays = unproject(uv);
  rays.values = rays.values.to(torch::kFloat32);
  return rays;
}

CameraIntrinsics network_input_intrinsics(const CameraIntrinsics& frame, const nn::networks::InputGeometry& g) {
  CameraIntrinsics out = frame;
  const auto k = nn::networks::scale_intrinsics(g, {frame.fx, frame.fy, frame.cx, frame.cy});
  out.fx = k.fx;
  out.fy = k.fy;
  out.cx = k.cx;
  out.cy = k.cy;
  out.width = g.width;
  out.height = g.height;
  return out;
}

}  // namespace uno::train
