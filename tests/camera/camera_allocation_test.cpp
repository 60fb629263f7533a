// The per-frame camera functions must not touch the heap; test_camera links
// a counting global allocator to check it.
#include <cmath>
#include <vector>

#include <gtest/gtest.h>

#include "support/allocation_counter.hpp"
#include "test_cameras.hpp"
#include "uno/camera/camera.hpp"

namespace uno {
namespace {

TEST(CameraAllocation, HotPathsDoNotAllocate) {
  for (const auto& named : test::all_test_intrinsics()) {
    const Camera camera = test::make_camera(named.intrinsics);
    const std::vector<Vec2> pixels = test::pixel_grid(camera, 32);
    double sink = 0.0;
    const std::size_t before = test::allocation_count();
    for (const Vec2& uv : pixels) {
      Vec3 bearing;
      Vec2 xy;
      Vec2 uv_back;
      Mat23 J_uv_p;
      Mat22 J_uv_xy;
      if (camera.unproject(uv, &bearing) && camera.project(bearing, &uv_back, &J_uv_p)) sink += uv_back.x();
      if (camera.undistort(uv, &xy) && camera.distort(xy, &uv_back, &J_uv_xy)) sink += J_uv_xy(0, 0);
    }
    EXPECT_EQ(test::allocation_count() - before, 0u) << named.name;
    EXPECT_TRUE(std::isfinite(sink));
  }
}

TEST(CameraAllocation, CountingAllocatorSeesAllocations) {
  const std::size_t before = test::allocation_count();
  // Through a volatile pointer so that the new/delete pair is not elided.
  int* volatile value = new int(7);
  EXPECT_EQ(test::allocation_count() - before, 1u);
  delete value;
}

}  // namespace
}  // namespace uno
