#include "build_paths.hpp"

namespace uno::test {

const char* test_binary_dir() { return UNO_TEST_BINARY_DIR; }
const char* cli_path() { return UNO_CLI_PATH; }

}  // namespace uno::test
