// Helpers shared by the tests: where the shared sequences are, and scratch
// folders that clean up after themselves.
#pragma once

#include <filesystem>
#include <string>

#include <gtest/gtest.h>

#include "build_paths.hpp"
#include "data_dir.hpp"

namespace uno::test {

using support::data_dir;

// Path of one shared sequence, or empty when it is absent (callers skip).
inline std::filesystem::path shared_sequence(const std::string& name) {
  const auto dir = data_dir() / name;
  return std::filesystem::is_directory(dir) ? dir : std::filesystem::path{};
}

#define UNO_REQUIRE_SEQUENCE(var, name)                                                        \
  const std::filesystem::path var = ::uno::test::shared_sequence(name);                        \
  if (var.empty()) GTEST_SKIP() << "shared sequence '" << name << "' not found under "         \
                                << ::uno::test::data_dir() << " (set UNO_DATA_DIR); skipping"

// A fresh, empty directory under the test binary dir, removed on destruction.
class ScratchDir {
 public:
  explicit ScratchDir(const std::string& tag) {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    std::string name = tag;
    if (info != nullptr) name += std::string("_") + info->test_suite_name() + "_" + info->name();
    path_ = std::filesystem::path(test_binary_dir()) / "scratch" / name;
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~ScratchDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  ScratchDir(const ScratchDir&) = delete;
  ScratchDir& operator=(const ScratchDir&) = delete;

  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& leaf) const { return path_ / leaf; }

 private:
  std::filesystem::path path_;
};

}  // namespace uno::test
