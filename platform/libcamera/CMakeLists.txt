# libcamera capture (libcamera:INDEX or libcamera:ID) for `uno run`, `uno
# record` and `uno cameras`. Its public headers (libcamera_source.hpp,
# libcamera_camera_list.hpp, luma_format.hpp) name no libcamera header;
# camera_manager.hpp and the .cpp files do. The conversions to grey, the
# pinhole guess and the stop signals are platform/capture's.
add_library(uno_platform_libcamera STATIC
  luma_format.cpp wake_fd.cpp camera_manager.cpp libcamera_device.cpp libcamera_camera_list.cpp)
target_include_directories(uno_platform_libcamera PUBLIC ${PROJECT_SOURCE_DIR}/platform)
# uno_tools: the sources name uno/tools/calibration_io.hpp (--calib files).
target_link_libraries(uno_platform_libcamera PUBLIC uno_tools uno_platform_capture
                                             PRIVATE PkgConfig::LIBCAMERA Threads::Threads)
