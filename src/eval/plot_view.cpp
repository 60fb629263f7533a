#include "eval/plot_view.hpp"

#include <array>
#include <cmath>

namespace uno {
namespace {

// The two axes along which the positions spread most, in index order.
PlotView spread_view(const std::vector<SE3>& poses) {
  Vec3 lo = poses.front().translation(), hi = lo;
  for (const SE3& T : poses) {
    lo = lo.cwiseMin(T.translation());
    hi = hi.cwiseMax(T.translation());
  }
  const Vec3 extent = hi - lo;
  int smallest = 0;
  for (int a = 1; a < 3; ++a) {
    if (extent[a] < extent[smallest]) smallest = a;
  }
  PlotView view;
  view.axis_h = smallest == 0 ? 1 : 0;
  view.axis_v = smallest == 2 ? 1 : 2;
  return view;
}

}  // namespace

PlotView choose_plot_view(const std::vector<SE3>& T_world_cam_gt) {
  if (T_world_cam_gt.empty()) return PlotView{};
  Vec3 down_sum = Vec3::Zero();
  for (const SE3& T : T_world_cam_gt) down_sum += T.rotation().col(1);  // the camera's +y (image down) in the world
  const Vec3 down = down_sum / static_cast<double>(T_world_cam_gt.size());
  int axis = 0;
  for (int a = 1; a < 3; ++a) {
    if (std::abs(down[a]) > std::abs(down[axis])) axis = a;
  }
  if (!(std::abs(down[axis]) >= kMinDownAxisCosine)) return spread_view(T_world_cam_gt);
  PlotView view;
  view.up_axis = axis;
  view.up_sign = down[axis] > 0 ? -1.0 : 1.0;
  view.axis_h = axis == 0 ? 1 : 0;
  view.axis_v = axis == 2 ? 1 : 2;
  // Right x upwards points at the viewer: e_h x e_v is +e_up for up axes
  // x and z and -e_up for y (index order). Seen from below, mirror.
  const double towards_viewer = axis == 1 ? -1.0 : 1.0;
  view.sign_h = towards_viewer == view.up_sign ? 1.0 : -1.0;
  return view;
}

}  // namespace uno
