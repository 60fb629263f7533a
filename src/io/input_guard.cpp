#include "io/input_guard.hpp"

#include <algorithm>
#include <filesystem>
#include <system_error>

namespace uno::io {
namespace {

namespace fs = std::filesystem;

// True when `inner` is `outer` or lies below it; both already canonical.
bool is_within(const fs::path& inner, const fs::path& outer) {
  return std::mismatch(outer.begin(), outer.end(), inner.begin(), inner.end()).first == outer.end();
}

}  // namespace

Status refuse_overwriting_input(const std::string& output, const std::string& input, const std::string& what) {
  if (output.empty() || input.empty()) return ok_status();
  std::error_code ec;
  if (!fs::exists(input, ec) || !fs::exists(output, ec)) return ok_status();
  const fs::path input_path = fs::canonical(input, ec);
  if (ec) return ok_status();
  const fs::path output_path = fs::canonical(output, ec);
  if (ec) return ok_status();
  const std::string prefix = what + " '" + output + "' ";
  if (fs::equivalent(input_path, output_path, ec)) {
    return usage_error(prefix + "is the input '" + input + "' itself: refusing to overwrite it");
  }
  if (fs::is_directory(input_path, ec) && is_within(output_path, input_path)) {
    return usage_error(prefix + "is a file of the input '" + input + "': refusing to overwrite it");
  }
  if (fs::is_directory(output_path, ec) && is_within(input_path, output_path)) {
    return usage_error(prefix + "is a folder holding the input '" + input + "': refusing to replace it");
  }
  return ok_status();
}

}  // namespace uno::io
