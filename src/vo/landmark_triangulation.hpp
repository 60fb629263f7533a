// Landmarks for the tracks of a newly posed frame: each track is
// triangulated from its first sighting (its origin) once the ray angle
// exceeds vo_params::kTriangulationMinParallaxDeg, and re-triangulated
// only when the baseline has grown by kRetriangulationGain, so a depth is
// replaced only by a clearly better one.
#pragma once

#include "uno/se3.hpp"
#include "vo/track_set.hpp"

namespace uno {

// max_reproj_norm: largest reprojection error in either view (normalised units).
void triangulate_new_points(TrackSet& tracks, const SE3& T_world_cam, double max_reproj_norm);

}  // namespace uno
