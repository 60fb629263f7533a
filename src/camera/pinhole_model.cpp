#include "camera/pinhole_model.hpp"

namespace uno::camera {

PinholeIntrinsics pinhole_intrinsics(const CameraIntrinsics& k) { return {k.fx, k.fy, k.cx, k.cy}; }

Vec2 plane_to_pixel(const PinholeIntrinsics& k, const Vec2& xy) {
  return {k.fx * xy.x() + k.cx, k.fy * xy.y() + k.cy};
}

Vec2 pixel_to_plane(const PinholeIntrinsics& k, const Vec2& uv_px) {
  return {(uv_px.x() - k.cx) / k.fx, (uv_px.y() - k.cy) / k.fy};
}

bool central_project(const Vec3& p_cam, Vec2* xy, Mat23* J_xy_p) {
  const double z = p_cam.z();
  if (!(z > 0.0)) return false;
  const double inv_z = 1.0 / z;
  const double x = p_cam.x() * inv_z;
  const double y = p_cam.y() * inv_z;
  // A point so close to the camera plane that X/Z overflows has no image.
  if (!std::isfinite(x) || !std::isfinite(y)) return false;
  *xy = Vec2(x, y);
  if (J_xy_p != nullptr) {
    *J_xy_p << inv_z, 0.0, -x * inv_z,  //
        0.0, inv_z, -y * inv_z;
  }
  return true;
}

}  // namespace uno::camera
