# V4L2 capture (/dev/videoN) for `uno run`, `uno record` and `uno cameras`.
# Its public headers (v4l2_source.hpp, camera_list.hpp, pixel_format.hpp,
# format_negotiation.hpp, mjpeg_decoder.hpp) name no Linux header; the
# ioctls live in the .cpp files and v4l2_ioctl.hpp. The conversions to grey,
# the pinhole guess and the stop signals are platform/capture's.
add_library(uno_platform_v4l2 STATIC
  pixel_format.cpp format_negotiation.cpp mjpeg_decoder.cpp
  v4l2_ioctl.cpp v4l2_device.cpp camera_list.cpp)
target_include_directories(uno_platform_v4l2 PUBLIC ${PROJECT_SOURCE_DIR}/platform)
# libjpeg-turbo decodes MJPEG (mjpeg_decoder.hpp says why this library); uno_tools:
# the sources name uno/tools/calibration_io.hpp (--calib files).
target_link_libraries(uno_platform_v4l2 PUBLIC uno_tools uno_platform_capture PRIVATE JPEG::JPEG)
