// The YAML configuration (`uno run --config FILE`): every key and value the
// file can hold goes through set_odometry_config_key's checks.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "uno/tools/odometry_config_io.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = uno::fuzz::input_file("config.yaml", data, size);
  (void)uno::load_odometry_config(path);
  return 0;
}
