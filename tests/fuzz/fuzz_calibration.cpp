// Calibration files, whichever format the content says (calib.txt, KITTI
// calib.txt, Kalibr / EuRoC / OpenCV YAML), with and without a size hint,
// and the EuRoC extrinsics reader over the same bytes.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "uno/tools/calibration_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = uno::fuzz::input_file("calib", data, size);
  (void)uno::load_calibration(path);
  (void)uno::load_calibration(path, uno::ImageSize{64, 48});
  (void)uno::load_euroc_T_body_cam(path);
  return 0;
}
