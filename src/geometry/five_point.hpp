// Minimal relative-pose solver: the essential matrices consistent with five
// correspondences (Stewenius, Engels, Nister 2006, "Recent developments on
// direct relative orientation": Groebner basis + action matrix).
//
// Convention: X_cur = R_cur_ref * X_ref + t_cur_ref, E = [t]_x R, and
// x_cur^T E x_ref = 0 for homogeneous normalised points x = (x, y, 1).
#pragma once

#include "geometry/capacity.hpp"
#include "uno/se3.hpp"

namespace uno {

// Writes the real solutions (each scaled to unit Frobenius norm, sign
// arbitrary) and returns how many there are (0..10). Deterministic, no heap.
int solve_five_point(const Vec3 (&x_ref)[kFivePointSampleSize], const Vec3 (&x_cur)[kFivePointSampleSize],
                     Mat3 (&E_out)[kFivePointMaxSolutions]);

}  // namespace uno
