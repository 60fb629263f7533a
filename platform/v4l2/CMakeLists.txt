# V4L2 capture (/dev/videoN) for `uno run`, `uno record` and `uno cameras`.
# Its public headers (v4l2_source.hpp, camera_list.hpp, pixel_format.hpp,
# format_negotiation.hpp, grey_conversion.hpp, mjpeg_decoder.hpp) name no
# Linux header; the ioctls live in the .cpp files and v4l2_ioctl.hpp.
add_library(uno_platform_v4l2 STATIC
  pixel_format.cpp format_negotiation.cpp grey_conversion.cpp mjpeg_decoder.cpp default_camera.cpp
  v4l2_ioctl.cpp v4l2_device.cpp camera_list.cpp stop_signals.cpp)
target_include_directories(uno_platform_v4l2 PUBLIC ${PROJECT_SOURCE_DIR}/platform)
# libjpeg-turbo decodes MJPEG (mjpeg_decoder.hpp says why this library).
target_link_libraries(uno_platform_v4l2 PUBLIC uno PRIVATE JPEG::JPEG)
