// The published intrinsics of the TUM RGB-D cameras (freiburg1/2/3), for
// sequences that come without a calibration file: the TUM folders are named
// after the camera (rgbd_dataset_freiburg1_xyz), the calibration is on the
// benchmark's web page only.
#pragma once

#include <optional>
#include <string_view>

#include "uno/camera/camera.hpp"

namespace uno::dataset {

// The intrinsics of the camera a folder name mentions ("freiburg1" or
// "fr1", any case), or nullopt.
std::optional<CameraIntrinsics> tum_intrinsics_for_folder(std::string_view folder_name);

}  // namespace uno::dataset
