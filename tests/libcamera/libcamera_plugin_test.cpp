// The module's table (libcamera_plugin.hpp) is the adapter: the entry point
// the loader looks up hands back every member, and they behave as the
// adapter's own functions. (The loader itself is exercised end to end by
// tests/cli: `uno run libcamera:...` from the build tree loads the module.)
#include "libcamera/libcamera_plugin.hpp"

#include <string>

#include <gtest/gtest.h>

namespace uno::platform {
namespace {

TEST(LibcameraPlugin, TheEntryPointHandsBackACompleteTable) {
  const LibcameraPlugin* plugin = uno_libcamera_plugin();
  ASSERT_NE(plugin, nullptr);
  EXPECT_EQ(plugin->abi, kLibcameraPluginAbi);
  EXPECT_NE(plugin->open, nullptr);
  EXPECT_NE(plugin->format, nullptr);
  EXPECT_NE(plugin->use_calibration, nullptr);
  EXPECT_NE(plugin->list_cameras, nullptr);
}

TEST(LibcameraPlugin, OpenIsTheAdaptersOpen) {
  LibcameraRequest request;
  request.camera = "uno-no-such-camera";
  auto source = uno_libcamera_plugin()->open(request);
  ASSERT_FALSE(source);
  EXPECT_EQ(source.error().code, ErrorCode::kInput) << source.error().message;
  EXPECT_NE(source.error().message.find("no libcamera camera 'uno-no-such-camera'"), std::string::npos)
      << source.error().message;
  for (const auto& camera : uno_libcamera_plugin()->list_cameras()) EXPECT_FALSE(camera.spec.empty());
}

}  // namespace
}  // namespace uno::platform
