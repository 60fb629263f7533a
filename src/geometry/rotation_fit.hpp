// Best rotation between two bundles of bearings (Kabsch / orthogonal
// Procrustes): the model of a camera that only turned.
#pragma once

#include <cstdint>
#include <span>

#include "uno/se3.hpp"

namespace uno {

// argmin_R sum |f_cur - R f_ref|^2 over unit bearings of the masked points.
// Returns false when fewer than two points are masked or they are collinear.
bool fit_rotation(std::span<const Vec3> x_ref, std::span<const Vec3> x_cur, std::span<const std::uint8_t> mask,
                  Mat3& R_cur_ref);

}  // namespace uno
