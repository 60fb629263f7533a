#include "data_dir.hpp"

#include <cstdlib>

namespace uno::support {

std::filesystem::path data_dir() {
  if (const char* env = std::getenv("UNO_DATA_DIR"); env != nullptr && *env != '\0') return env;
  return UNO_DEFAULT_DATA_DIR;
}

}  // namespace uno::support
