#include "vo/landmark_triangulation.hpp"

#include "pose/triangulation.hpp"
#include "vo/vo_params.hpp"

namespace uno {

void triangulate_new_points(TrackSet& tracks, const SE3& T_world_cam, double max_reproj_norm) {
  const SE3 T_cam_world = T_world_cam.inverse();
  for (int i = 0; i < tracks.size(); ++i) {
    const TrackOrigin& origin = tracks.origin(i);
    const SE3 T_cur_origin = T_cam_world * origin.T_world_cam;
    const Triangulated tri = triangulate_two_view(T_cur_origin, origin.xy_norm, tracks.xy_norm()[i]);
    if (!tri.valid || tri.parallax_deg < vo_params::kTriangulationMinParallaxDeg) continue;
    if (tracks.has_point(i) && tri.parallax_deg < vo_params::kRetriangulationGain * tracks.point_parallax_deg(i))
      continue;
    const Vec3 p_cur = T_cur_origin * tri.p_ref;
    const Vec2 err_cur = p_cur.head<2>() / p_cur.z() - tracks.xy_norm()[i];
    const Vec2 err_ref = tri.p_ref.head<2>() / tri.p_ref.z() - origin.xy_norm;
    if (err_cur.norm() > max_reproj_norm || err_ref.norm() > max_reproj_norm) continue;
    tracks.set_point(i, origin.T_world_cam * tri.p_ref, tri.parallax_deg);
  }
}

}  // namespace uno
