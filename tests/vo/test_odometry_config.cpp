// OdometryConfig YAML: the bundle-adjustment switch and its errors.
#include <gtest/gtest.h>

#include <fstream>

#include "support/test_data.hpp"
#include "uno/odometry_config.hpp"

namespace uno::test {
namespace {

Result<OdometryConfig> load(const ScratchDir& dir, const std::string& text) {
  const std::string path = (dir / "config.yaml").string();
  std::ofstream(path) << text;
  return load_odometry_config(path);
}

TEST(OdometryConfig, BundleAdjustmentSwitch) {
  const ScratchDir dir("config");
  EXPECT_TRUE(OdometryConfig{}.bundle_adjustment);
  for (const char* off : {"bundle_adjustment: false\n", "bundle_adjustment: 0\n"}) {
    auto config = load(dir, off);
    ASSERT_TRUE(config.ok()) << config.error().message;
    EXPECT_FALSE(config->bundle_adjustment) << off;
  }
  auto on = load(dir, "bundle_adjustment: true\nmax_features: 300\n");
  ASSERT_TRUE(on.ok()) << on.error().message;
  EXPECT_TRUE(on->bundle_adjustment);
  EXPECT_EQ(on->max_features, 300);
}

TEST(OdometryConfig, BadBundleAdjustmentValueIsAUsageErrorNamingTheKey) {
  const ScratchDir dir("config");
  auto config = load(dir, "bundle_adjustment: maybe\n");
  ASSERT_FALSE(config.ok());
  EXPECT_EQ(config.error().code, ErrorCode::kUsage);
  EXPECT_NE(config.error().message.find("bundle_adjustment"), std::string::npos);
}

}  // namespace
}  // namespace uno::test
