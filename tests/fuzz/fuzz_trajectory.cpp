// Trajectory files (`uno eval`'s inputs, the datasets' ground truth): the
// format guess and both readers over the same bytes.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "uno/tools/trajectory_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = uno::fuzz::input_file("trajectory.txt", data, size);
  (void)uno::detect_trajectory_format(path);
  (void)uno::read_trajectory(path, uno::TrajectoryFormat::kTum);
  (void)uno::read_trajectory(path, uno::TrajectoryFormat::kKitti);
  return 0;
}
