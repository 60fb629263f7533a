// On the host (and in CI's container) libcamera starts and finds no camera:
// opening one must be a clean input error that says so, not a crash.
#include <gtest/gtest.h>

#include <string>

#include "libcamera/libcamera_camera_list.hpp"
#include "libcamera/libcamera_source.hpp"

namespace uno::platform {
namespace {

TEST(LibcameraOpen, NoSuchCameraIsAnInputErrorListingThePresentOnes) {
  LibcameraRequest request;
  request.camera = "uno-no-such-camera";
  auto source = LibcameraSource::open(request);
  ASSERT_FALSE(source);
  EXPECT_EQ(source.error().code, ErrorCode::kInput) << source.error().message;
  EXPECT_NE(source.error().message.find("no libcamera camera 'uno-no-such-camera'"), std::string::npos)
      << source.error().message;
  EXPECT_NE(source.error().message.find("uno cameras"), std::string::npos);
}

TEST(LibcameraOpen, AnIndexPastTheLastCameraIsNoSuchCamera) {
  LibcameraRequest request;
  request.camera = "99";
  auto source = LibcameraSource::open(request);
  ASSERT_FALSE(source);
  EXPECT_EQ(source.error().code, ErrorCode::kInput);
  // Twice: the shared camera manager is started again after the first let go.
  EXPECT_FALSE(LibcameraSource::open(request));
}

TEST(LibcameraOpen, ListingNeverFails) {
  for (const auto& camera : list_libcamera_cameras()) EXPECT_FALSE(camera.spec.empty());
}

}  // namespace
}  // namespace uno::platform
